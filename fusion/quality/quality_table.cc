#include "fusion/quality/quality_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tcap::quality {
namespace {

constexpr std::size_t kMaxPeopleRows = 20;
constexpr std::size_t kWorstJoints = 5;

/// `v` with `digits` decimals right-aligned in `width`, or "-" when unknown.
std::string Num(double v, int width, int digits) {
  return std::isfinite(v) ? fmt::format("{:>{}.{}f}", v, width, digits) : fmt::format("{:>{}}", "-", width);
}

/// A fraction as a percentage.
std::string Pct(double fraction, int width, int digits = 0) { return Num(100.0 * fraction, width, digits); }

void PrintReprojection(const QualityReport& r, std::ostream& out) {
  out << fmt::format("Reprojection error vs 2D detections (px; gate max({:.0f} px, {:.0f}% of person size))\n",
                     r.options.gate_min_px, 100.0 * r.options.gate_fraction);
  out << fmt::format("  {:<16} {:>7} {:>7} {:>17} {:>6}\n", "camera", "median", "p90", "matched/projected", "rate%");
  auto row = [&](const std::string& name, const ErrorStats& s) {
    out << fmt::format("  {:<16} {} {} {:>17} {}\n", name, Num(s.median_px, 7, 1), Num(s.p90_px, 7, 1),
                       fmt::format("{}/{}", s.matched, s.projected), Pct(s.match_rate(), 6));
  };
  for (const CameraReprojection& c : r.reprojection.cameras) row(c.camera, c.all);
  row("all", r.reprojection.all);
  std::vector<std::size_t> order;
  for (std::size_t j = 0; j < r.reprojection.joints.size(); ++j)
    if (std::isfinite(r.reprojection.joints[j].median_px)) order.push_back(j);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return r.reprojection.joints[a].median_px > r.reprojection.joints[b].median_px;
  });
  if (order.empty()) return;
  out << "  worst joints (median px):";
  for (std::size_t i = 0; i < std::min(order.size(), kWorstJoints); ++i)
    out << fmt::format(" {} {:.1f}", r.joint_names[order[i]], r.reprojection.joints[order[i]].median_px);
  out << "\n";
}

void PrintPeople(const QualityReport& r, std::ostream& out) {
  out << fmt::format("People ({} ids)\n", r.people.size());
  out << fmt::format("  {:>5} {:>6} {:>4} {:>13} {:>7} {:>7} {:>6} {:>8} {:>6} {:>6} {:>6} {:>5}\n", "id", "frames",
                     "runs", "first-last", "boneCV%", "noface%", "asym%", "acc m/s2", "m/s", "Lhand%", "Rhand%", "face%");
  std::vector<const TrackReport*> order;
  for (const TrackReport& t : r.people) order.push_back(&t);
  std::stable_sort(order.begin(), order.end(), [](const TrackReport* a, const TrackReport* b) { return a->frames > b->frames; });
  for (std::size_t i = 0; i < std::min(order.size(), kMaxPeopleRows); ++i) {
    const TrackReport& t = *order[i];
    out << fmt::format("  {:>5} {:>6} {:>4} {:>13} {} {} {} {} {} {} {} {}\n", t.id, t.frames, t.runs.size(),
                       fmt::format("{}-{}", t.first, t.last), Pct(t.median_bone_cv, 7, 1),
                       Pct(t.median_body_bone_cv, 7, 1), Pct(t.median_asymmetry, 6, 1),
                       Num(t.mean_acceleration, 8, 2), Num(t.mean_speed, 6, 2), Pct(t.parts[0].rate, 6),
                       Pct(t.parts[1].rate, 6), Pct(t.parts[2].rate, 5));
  }
  if (order.size() > kMaxPeopleRows)
    out << fmt::format("  ... {} shorter tracks (see the JSON)\n", order.size() - kMaxPeopleRows);
}

}  // namespace

void PrintQualityTable(const QualityReport& r, std::ostream& out) {
  out << fmt::format("Quality of {} frames ({}-{}), layout {}, {} cameras, {}\n", r.frames, r.first_frame, r.last_frame,
                     r.layout, r.camera_names.size(), r.fps > 0 ? fmt::format("{:g} fps", r.fps) : "fps unknown");
  PrintReprojection(r, out);
  PrintPeople(r, out);
}

std::string QualitySummaryLine(const QualityReport& r) {
  std::size_t long_tracks = 0;
  for (const TrackReport& t : r.people) long_tracks += static_cast<int>(t.frames) >= r.options.min_track_frames ? 1 : 0;
  std::string line = fmt::format("quality: {} people ({} with >= {} frames)", r.people.size(), long_tracks,
                                 r.options.min_track_frames);
  if (r.main_id >= 0)
    line += fmt::format(", main id {} in {:.1f}% of {} frames", r.main_id, 100.0 * r.main_id_fraction(), r.frames);
  line += fmt::format(", reprojection median {} px ({}% matched), bone CV median {}% ({}% without face bones",
                      Num(r.reprojection.all.median_px, 0, 1), Pct(r.reprojection.all.match_rate(), 0),
                      Pct(r.median_bone_cv, 0, 1), Pct(r.median_body_bone_cv, 0, 1));
  if (const TrackReport* main = r.MainTrack(); main && r.people.size() > 1)
    line += fmt::format("; main id {}%", Pct(main->median_bone_cv, 0, 1));
  line += ")";
  if (r.parts_recorded)
    line += fmt::format(", hands L {}% R {}%, face {}%", Pct(r.parts[0].rate, 0), Pct(r.parts[1].rate, 0),
                        Pct(r.parts[2].rate, 0));
  else
    line += ", no hand/face observations recorded";
  return line;
}

}  // namespace tcap::quality
