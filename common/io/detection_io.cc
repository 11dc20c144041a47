#include "common/io/detection_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include <fmt/format.h>

#include "common/io/io_error.h"
#include "common/io/json_util.h"
#include "common/io/text_reader.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

constexpr int kBody25SkelType = 4;
constexpr double kMinNormalized = -0.05, kMaxNormalized = 1.05;
constexpr double kMaxScore = kMaxDetectionScore;

// Skeleton type ids of the 4D-association code (FORMAT.md 1), to name what a file holds.
std::string SkelTypeName(long long id) {
  static const char* const kNames[] = {"SKEL19", "SKEL17", "SKEL15", "COCO18", "BODY25", "OPTITRACK21", "SHELF15", "MPIIHAND21"};
  if (id == -1) return "none";
  if (id >= 0 && id < 8) return kNames[id];
  return "unknown";
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

// Reads one frame of a 4DA file. The per-token lambdas build strings only on failure.
ViewDetections ReadFrame4DA(detail::TokenReader& r, int frame, const SkeletonLayout& layout, double sx, double sy) {
  ViewDetections view = ViewDetections::Empty(layout.joint_count(), layout.limb_count());
  const std::string frame_ctx = "frame " + std::to_string(frame);
  auto joint_ctx = [&](int j) { return frame_ctx + ", joint " + std::to_string(j) + " (" + layout.joint_names[j] + ")"; };
  std::vector<double> xs, ys;
  for (int j = 0; j < layout.joint_count(); ++j) {
    const long long n = r.ReadInt([&] { return joint_ctx(j) + ": expected the candidate count (an integer)"; });
    if (n < 0 || n > kMaxCandidatesPerJoint) {
      r.Fail(joint_ctx(j) + ": candidate count " + std::to_string(n) + " is outside 0.." +
             std::to_string(kMaxCandidatesPerJoint));
    }
    const int count = static_cast<int>(n);
    xs.resize(count);
    ys.resize(count);
    // Row-major 3 x n: all x, then all y, then all scores (FORMAT.md 0).
    for (int row = 0; row < 2; ++row) {
      const char* axis = row == 0 ? "x" : "y";
      std::vector<double>& dst = row == 0 ? xs : ys;
      for (int i = 0; i < count; ++i) {
        const double v = r.ReadDouble([&] { return joint_ctx(j) + ": expected " + std::to_string(count) + " " + axis + "-coordinates"; });
        if (v < kMinNormalized || v > kMaxNormalized) {
          r.Fail(joint_ctx(j) + ", candidate " + std::to_string(i) + ": " + axis + " = " + Num(v) +
                 " is outside the normalised range [-0.05, 1.05] (coordinates must be divided by the image size)");
        }
        dst[i] = v;
      }
    }
    auto& cands = view.candidates[j];
    cands.resize(count);
    for (int i = 0; i < count; ++i) {
      const double s = r.ReadDouble([&] { return joint_ctx(j) + ": expected " + std::to_string(count) + " scores"; });
      if (s < 0 || s > kMaxScore) {
        r.Fail(joint_ctx(j) + ", candidate " + std::to_string(i) + ": score " + Num(s) + " is outside [0, 10]");
      }
      cands[i].pixel = Eigen::Vector2d(xs[i] * sx, ys[i] * sy);
      cands[i].score = s;
    }
  }
  for (int k = 0; k < layout.limb_count(); ++k) {
    // Not a structured binding: the lambdas below capture them (clang 14 cannot).
    const int a = layout.limbs[k].first, b = layout.limbs[k].second;
    const int rows = static_cast<int>(view.candidates[a].size());
    const int cols = static_cast<int>(view.candidates[b].size());
    auto paf_ctx = [&] {
      return frame_ctx + ", PAF " + std::to_string(k) + " (" + layout.joint_names[a] + "-" + layout.joint_names[b] + ")";
    };
    Eigen::MatrixXd& m = view.pafs[k];
    m.resize(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int c = 0; c < cols; ++c) {
        const double v = r.ReadDouble([&] {
          return paf_ctx() + ": expected a " + std::to_string(rows) + " x " + std::to_string(cols) + " matrix (" +
                 std::to_string(rows * cols) + " values, sizes from the joint counts)";
        });
        if (v < 0 || v > kMaxScore) {
          r.Fail(paf_ctx() + ", entry (" + std::to_string(i) + ", " + std::to_string(c) + "): " + Num(v) +
                 " is outside [0, 10]");
        }
        m(i, c) = v > 0 ? std::pow(v, kPafExponent) : 0.0;
      }
    }
  }
  return view;
}

// The known layouts, to tell the user what a wrong OpenPose value count probably is.
std::string GuessLayoutFromCount(size_t values) {
  if (values % 3 != 0) return "not a multiple of 3";
  const size_t joints = values / 3;
  std::string s = std::to_string(joints) + " joints";
  if (joints == 18) s += ", OpenPose's COCO-18 model?";
  if (joints == 17) s += ", COCO-17?";
  if (joints == 25) s += ", BODY_25";
  return s;
}

bool IsKeypointsJson(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string suffix = "_keypoints.json";
  return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Sort key of an OpenPose file name: the text before its last digit run, that run's value
// (frame numbers need not be zero-padded), then the whole name.
using OpenPoseFrameKey = std::tuple<std::string, unsigned long long, std::string>;
OpenPoseFrameKey FrameKey(const std::string& name) {
  const std::string stem = name.substr(0, name.size() - std::string("_keypoints.json").size());
  size_t end = stem.find_last_of("0123456789");
  if (end == std::string::npos) return {stem, 0, name};
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  // More than 18 digits is no frame number; such names keep their text order.
  const std::string digits = stem.substr(begin, end + 1 - begin);
  const unsigned long long number = digits.size() > 18 ? 0 : std::stoull(digits);
  return {stem.substr(0, begin), number, name};
}

// Keeps the kMaxCandidatesPerJoint most confident candidates of every joint of `view`,
// updating each person's candidate index `index[p][j]` (-1 for a dropped one). Returns how
// many candidates were dropped.
int CapCandidates(ViewDetections* view, std::vector<std::vector<int>>* index) {
  int dropped = 0;
  for (size_t j = 0; j < view->candidates.size(); ++j) {
    std::vector<JointCandidate>& cands = view->candidates[j];
    if (cands.size() <= static_cast<size_t>(kMaxCandidatesPerJoint)) continue;
    std::vector<int> order(cands.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cands[a].score > cands[b].score; });
    std::vector<int> new_index(cands.size(), -1);
    std::vector<JointCandidate> kept;
    for (int k = 0; k < kMaxCandidatesPerJoint; ++k) {
      new_index[order[k]] = k;
      kept.push_back(cands[order[k]]);
    }
    dropped += static_cast<int>(cands.size()) - kMaxCandidatesPerJoint;
    cands = std::move(kept);
    for (std::vector<int>& person : *index) {
      if (person[j] >= 0) person[j] = new_index[person[j]];
    }
  }
  return dropped;
}

std::vector<ViewDetections> LoadOpenPoseFolder(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_regular_file() && IsKeypointsJson(entry.path())) files.push_back(entry.path());
  }
  if (ec) throw IoError(folder.string() + ": cannot list the folder: " + ec.message());
  if (files.empty()) throw IoError(folder.string() + ": no OpenPose *_keypoints.json files in the folder");
  // By frame number, not by name: "2_keypoints.json" comes before "10_keypoints.json".
  std::vector<std::pair<OpenPoseFrameKey, fs::path>> keyed;
  for (const auto& f : files) keyed.emplace_back(FrameKey(f.filename().string()), f);
  std::sort(keyed.begin(), keyed.end());
  std::vector<ViewDetections> frames;
  frames.reserve(files.size());
  int dropped = 0, crowded_frames = 0;
  for (const auto& [key, f] : keyed) {
    int frame_dropped = 0;
    frames.push_back(LoadOpenPoseJson(f.string(), Body25Layout(), &frame_dropped));
    dropped += frame_dropped;
    crowded_frames += frame_dropped > 0;
  }
  if (dropped > 0) {
    fmt::print(stderr, "warning: {}: {} of {} frames have more than {} candidates of a joint; kept the {} most confident "
               "of each, dropped {} candidates\n", folder.string(), crowded_frames, frames.size(), kMaxCandidatesPerJoint,
               kMaxCandidatesPerJoint, dropped);
  }
  return frames;
}

}  // namespace

std::vector<ViewDetections> LoadDetections4DA(const std::string& path, const Camera& camera) {
  detail::TokenReader r(path);
  const long long type = r.ReadInt([] { return std::string("header: expected the skeleton type id (an integer)"); });
  if (type != kBody25SkelType) {
    r.Fail("header: skeleton type " + std::to_string(type) + " (" + SkelTypeName(type) +
           ") is not supported; the only supported type is 4 (BODY25)");
  }
  const long long frames = r.ReadInt([] { return std::string("header: expected the frame count (an integer)"); });
  if (frames < 0 || frames > 10'000'000) r.Fail("header: frame count " + std::to_string(frames) + " is outside 0..10000000");
  const SkeletonLayout& layout = Body25Layout();
  // The 4DA evaluator scales by (W-1, H-1) (FORMAT.md 2), so pixel 1.0 is the last column.
  const double sx = camera.width() - 1, sy = camera.height() - 1;
  std::vector<ViewDetections> out;
  out.reserve(static_cast<size_t>(std::min<long long>(frames, 100000)));
  for (int f = 0; f < frames; ++f) out.push_back(ReadFrame4DA(r, f, layout, sx, sy));
  r.ExpectEnd(std::to_string(frames) + " frames (the count in the header)");
  return out;
}

ViewDetections LoadOpenPoseJson(const std::string& path, const SkeletonLayout& layout, int* dropped_candidates) {
  const nlohmann::json doc = detail::LoadJsonFile(path);
  if (!doc.is_object()) throw IoError(path + ": expected a JSON object with a \"people\" array, found " + detail::JsonPreview(doc));
  const auto people_it = doc.find("people");
  if (people_it == doc.end()) throw IoError(path + ": missing field \"people\" (the OpenPose array of detected persons)");
  if (!people_it->is_array()) throw IoError(path + ": field \"people\": expected an array, found " + detail::JsonPreview(*people_it));
  const int J = layout.joint_count();
  ViewDetections view = ViewDetections::Empty(J, layout.limb_count());
  // index[p][j]: candidate index of person p's joint j, or -1 where OpenPose found nothing.
  std::vector<std::vector<int>> index;
  for (size_t p = 0; p < people_it->size(); ++p) {
    const std::string where = "people[" + std::to_string(p) + "]";
    const nlohmann::json& person = (*people_it)[p];
    if (!person.is_object()) throw IoError(path + ": " + where + ": expected an object, found " + detail::JsonPreview(person));
    const auto kp = person.find("pose_keypoints_2d");
    if (kp == person.end()) throw IoError(path + ": " + where + ": missing field \"pose_keypoints_2d\"");
    const std::string field = where + ".pose_keypoints_2d";
    if (kp->is_array() && kp->size() != static_cast<size_t>(3 * J)) {
      throw IoError(path + ": " + field + ": expected " + std::to_string(3 * J) + " values (x, y, confidence for the " +
                    std::to_string(J) + " joints of " + layout.name + "), found " + std::to_string(kp->size()) + " (" +
                    GuessLayoutFromCount(kp->size()) + ")");
    }
    const std::vector<double> v = detail::ReadNumberArray(*kp, path, field, {static_cast<size_t>(3 * J)},
                                                          "x, y, confidence per joint, in pixels");
    std::vector<int>& idx = index.emplace_back(J, -1);
    for (int j = 0; j < J; ++j) {
      const double c = v[3 * j + 2];
      if (c < 0 || c > 1) {
        throw IoError(path + ": " + field + "[" + std::to_string(3 * j + 2) + "]: confidence of joint " + std::to_string(j) +
                      " (" + layout.joint_names[j] + ") is " + Num(c) + ", expected a value in [0, 1]");
      }
      if (c <= 0) continue;  // OpenPose writes (0, 0, 0) for joints it did not find
      idx[j] = static_cast<int>(view.candidates[j].size());
      view.candidates[j].push_back(JointCandidate{Eigen::Vector2d(v[3 * j], v[3 * j + 1]), c, {}});
    }
  }
  const int dropped = CapCandidates(&view, &index);
  if (dropped_candidates) *dropped_candidates = dropped;
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    Eigen::MatrixXd& m = view.pafs[k];
    m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(view.candidates[a].size()),
                              static_cast<Eigen::Index>(view.candidates[b].size()));
    for (const auto& idx : index) {
      if (idx[a] >= 0 && idx[b] >= 0) m(idx[a], idx[b]) = 1.0;
    }
  }
  return view;
}

std::vector<std::vector<ViewDetections>> LoadDetectionStreams(const std::string& dir,
                                                              const std::vector<Camera>& cameras) {
  if (cameras.empty()) throw IoError(dir + ": no cameras given, so no detection files to look for");
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw IoError(dir + ": detection folder not found");
  auto text_file = [&](const Camera& c) { return root / (c.name() + ".txt"); };
  auto json_folder = [&](const Camera& c) { return root / c.name(); };
  bool any_text = false, all_text = true, any_json = false, all_json = true;
  for (const Camera& c : cameras) {
    const bool t = fs::is_regular_file(text_file(c)), j = fs::is_directory(json_folder(c));
    any_text = any_text || t;
    all_text = all_text && t;
    any_json = any_json || j;
    all_json = all_json && j;
  }
  // Complete text input wins; otherwise complete OpenPose folders; otherwise report the
  // first gap in whichever layout the folder seems to use (text when it is empty).
  const bool use_text = all_text || (!all_json && (any_text || !any_json));
  if (!all_text && !all_json) {
    // Name the first camera whose input is missing in the layout the folder seems to use.
    for (const Camera& c : cameras) {
      if (use_text && !fs::is_regular_file(text_file(c))) {
        throw IoError(text_file(c).string() + ": detection file of camera \"" + c.name() +
                      "\" not found (expected <camera name>.txt for every camera, or a folder <camera name>/ of "
                      "OpenPose *_keypoints.json files for every camera)");
      }
      if (!use_text && !fs::is_directory(json_folder(c))) {
        throw IoError(json_folder(c).string() + ": OpenPose folder of camera \"" + c.name() + "\" not found");
      }
    }
  }
  std::vector<std::vector<ViewDetections>> per_view;
  per_view.reserve(cameras.size());
  for (const Camera& c : cameras) {
    per_view.push_back(use_text ? LoadDetections4DA(text_file(c).string(), c) : LoadOpenPoseFolder(json_folder(c)));
  }
  return per_view;
}

std::vector<FrameDetections> LoadDetectionSequence(const std::string& dir, const std::vector<Camera>& cameras) {
  std::vector<std::vector<ViewDetections>> per_view = LoadDetectionStreams(dir, cameras);
  for (size_t v = 1; v < cameras.size(); ++v) {
    if (per_view[v].size() != per_view[0].size()) {
      throw IoError(dir + ": cameras disagree on the frame count: camera \"" + cameras[0].name() + "\" has " +
                    std::to_string(per_view[0].size()) + " frames but camera \"" + cameras[v].name() + "\" has " +
                    std::to_string(per_view[v].size()));
    }
  }
  std::vector<FrameDetections> out(per_view[0].size());
  for (size_t f = 0; f < out.size(); ++f) {
    out[f].reserve(cameras.size());
    for (auto& view : per_view) out[f].push_back(std::move(view[f]));
  }
  return out;
}

}  // namespace tcap
