#include "orchestration/cluster/cluster_losses.h"

#include <fmt/format.h>

#include <filesystem>

#include "common/io/keypoints3d_io.h"

namespace tcap {

int64_t CountWrittenFrames(const std::string& keypoints_dir, int64_t expected_frames) {
  int64_t written = 0;
  for (int64_t f = 0; f < expected_frames; ++f)
    written += std::filesystem::exists(std::filesystem::path(keypoints_dir) / Keypoints3DFileName(static_cast<int>(f)));
  return written;
}

namespace {

int64_t Figure(const nlohmann::json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return 0;
  return object[key].get<int64_t>();
}

}  // namespace

ClusterLosses CountClusterLosses(const nlohmann::json& summary, int64_t expected_frames, int64_t frames_written) {
  ClusterLosses losses;
  losses.expected_frames = expected_frames;
  losses.frames_written = frames_written;
  const nlohmann::json fusion = summary.value("fusion", nlohmann::json::object());
  losses.fusion_frames_lost = Figure(fusion, "frames_lost");
  losses.views_missing = Figure(fusion, "views_missing");
  for (const nlohmann::json& node : summary.value("nodes", nlohmann::json::array())) {
    const std::string name = node.value("name", std::string());
    if (name.rfind("edge-", 0) != 0) continue;
    const nlohmann::json s = node.value("summary", nlohmann::json());
    EdgeFrames e;
    e.name = name;
    e.restarts = node.value("restarts", 0);
    if (!s.is_object()) {
      e.no_summary = true;
      e.offered = e.lost = expected_frames;
      e.overload = e.restarts == 0 ? expected_frames : 0;
      losses.overload_lost += e.overload;
      losses.edges.push_back(std::move(e));
      continue;
    }
    e.offered = Figure(s, "frames_offered");
    e.published = Figure(s, "frames_published");
    e.lost = Figure(s, "frames_lost");
    e.behind = Figure(s, "frames_behind");
    e.late_start = Figure(s, "frames_late_start");
    e.overload = e.behind + (e.restarts == 0 ? e.late_start : 0);
    losses.overload_lost += e.overload;
    losses.edges.push_back(std::move(e));
  }
  return losses;
}

nlohmann::json LossesJson(const ClusterLosses& l) {
  nlohmann::json edges = nlohmann::json::array();
  for (const EdgeFrames& e : l.edges)
    edges.push_back({{"name", e.name}, {"restarts", e.restarts}, {"offered", e.offered}, {"published", e.published},
                     {"lost", e.lost}, {"behind", e.behind}, {"late_start", e.late_start}, {"overload", e.overload},
                     {"no_summary", e.no_summary}});
  return {{"ok", l.ok()}, {"expected", l.expected_frames}, {"written", l.frames_written},
          {"fusion_frames_lost", l.fusion_frames_lost}, {"views_missing", l.views_missing},
          {"overload_lost", l.overload_lost}, {"edges", edges}};
}

void PrintClusterLosses(const ClusterLosses& l, std::ostream& out) {
  if (l.expected_frames > 0)
    out << fmt::format("frames written {} of {} ({} never written); fusion: {} frame ids never assembled, {} views "
                       "missing\n",
                       l.frames_written, l.expected_frames, l.expected_frames - l.frames_written, l.fusion_frames_lost,
                       l.views_missing);
  bool any = false;
  for (const EdgeFrames& e : l.edges) {
    if (e.lost == 0) continue;
    if (!any) out << fmt::format("{:<12} {:>8} {:>9} {:>6} {:>7} {:>11} {:>9}\n", "edge", "offered", "published", "lost",
                                 "behind", "late start", "restarts");
    any = true;
    out << fmt::format("{:<12} {:>8} {:>9} {:>6} {:>7} {:>11} {:>9}{}\n", e.name, e.offered, e.published, e.lost,
                       e.behind, e.late_start, e.restarts, e.no_summary ? "  no summary: stopped before it ran" : "");
  }
  if (!any) out << "edges: every frame offered was published\n";
  if (l.ok()) {
    out << "frames: OK (no frame lost to overload)\n";
    return;
  }
  out << fmt::format(
      "frames: NOT OK: the edges lost {} frames to overload (skipped behind their frame clock, or due before they "
      "started): the machine cannot keep up with this rig at this frame rate; lower the fps or the cameras per host\n",
      l.overload_lost);
}

}  // namespace tcap
