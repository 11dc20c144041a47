// `tcap calibration check` (declared in calibration_command.h): a run's detections against
// the rig's calibration, camera by camera (calibration/check).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "calibration/check/check_sequence.h"
#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "common/recording/recording_reader.h"
#include "fusion/quality/sample_statistics.h"
#include "orchestration/cli/calibration_command.h"
#include "orchestration/process/recorded_sequence.h"

namespace tcap {
namespace {

/// What the check runs on.
struct CheckInput {
  std::vector<Camera> cameras;
  SkeletonLayout layout;
  std::vector<std::int64_t> frame_ids;
  std::vector<FrameDetections> frames;
};

CheckInput LoadInput(const CalibrationCheckArgs& args, std::ostream& err) {
  if (args.recording.empty() == args.detections.empty())
    throw std::invalid_argument("give either --recording or --detections");
  CheckInput input;
  if (!args.detections.empty()) {
    if (args.calibration.empty()) throw std::invalid_argument("--detections needs --calibration (the rig to check)");
    input.cameras = LoadCalibration(args.calibration);
    input.layout = Body25Layout();
    input.frames = LoadDetectionSequence(args.detections, input.cameras);
    for (size_t f = 0; f < input.frames.size(); ++f) input.frame_ids.push_back(static_cast<std::int64_t>(f));
  } else {
    RecordingSequence recording = ReadRecordingSequence(args.recording);
    for (const std::string& warning : recording.warnings) err << "tcap calibration check: warning: " << warning << "\n";
    input.cameras = std::move(recording.cameras);
    if (!args.calibration.empty()) {
      std::vector<Camera> cameras = LoadCalibration(args.calibration);
      CheckRecordingCameras(args.recording, input.cameras, args.calibration, cameras);
      input.cameras = std::move(cameras);
    }
    input.layout = std::move(recording.layout);
    input.frame_ids = std::move(recording.frame_ids);
    input.frames = std::move(recording.frames);
  }
  const std::string& source = args.recording.empty() ? args.detections : args.recording;
  if (input.cameras.size() < 3)
    throw std::invalid_argument(fmt::format("{}: {} cameras; the check needs at least 3 (leaving one out must leave two)",
                                            args.recording.empty() ? args.calibration : args.recording,
                                            input.cameras.size()));
  if (input.frames.empty()) throw std::invalid_argument(source + " holds no frames of detections");
  return input;
}

/// A camera's figures over the windows it was judged in.
struct CameraSummary {
  int judged = 0;
  std::size_t count = 0;
  double median_px = 0, p90_px = 0, shift_px = 0, max_shift_px = 0;  ///< NaN when never judged
};

CameraSummary Summarise(const std::vector<CheckWindow>& windows, size_t c) {
  CameraSummary s;
  std::vector<double> medians, p90s, shifts;
  for (const CheckWindow& w : windows) {
    s.count += w.cameras[c].count;
    if (!w.judged[c]) continue;
    ++s.judged;
    medians.push_back(w.cameras[c].median_px);
    p90s.push_back(w.cameras[c].p90_px);
    shifts.push_back(w.cameras[c].shift_px);
  }
  s.median_px = Median(medians);
  s.p90_px = Median(p90s);
  s.shift_px = Median(shifts);
  s.max_shift_px = shifts.empty() ? std::nan("") : *std::max_element(shifts.begin(), shifts.end());
  return s;
}

std::string Px(double v) { return std::isnan(v) ? "-" : fmt::format("{:.1f}", v); }

void PrintSummary(const SequenceCheck& check, std::ostream& out) {
  out << fmt::format("{:<12} {:>7} {:>11} {:>9} {:>9} {:>10} {:>14}  {}\n", "camera", "windows", "median (px)",
                     "p90 (px)", "residuals", "shift (px)", "max shift (px)", "state");
  for (size_t c = 0; c < check.cameras.size(); ++c) {
    const CameraSummary s = Summarise(check.windows, c);
    const CameraCheck& camera = check.cameras[c];
    std::string state = "ok";
    if (camera.moved)
      state = fmt::format("MOVED at frame {}", camera.moved_at_frame);
    else if (s.judged == 0)
      state = "not judged (too few keypoints seen by 3 cameras)";
    out << fmt::format("{:<12} {:>7} {:>11} {:>9} {:>9} {:>10} {:>14}  {}\n", camera.camera,
                       fmt::format("{}/{}", s.judged, check.windows.size()), Px(s.median_px), Px(s.p90_px), s.count,
                       Px(s.shift_px), Px(s.max_shift_px), state);
  }
}

void PrintWindows(const SequenceCheck& check, std::ostream& out) {
  for (size_t c = 0; c < check.cameras.size(); ++c) {
    out << fmt::format("camera {}: {:>11} {:>11} {:>9} {:>9} {:>10}\n", check.cameras[c].camera, "frames", "median (px)",
                       "p90 (px)", "residuals", "shift (px)");
    for (const CheckWindow& w : check.windows) {
      const ResidualStats& r = w.cameras[c];
      out << fmt::format("  {:>17} {:>11} {:>9} {:>9} {:>10}{}\n", fmt::format("{}-{}", w.first_frame, w.last_frame),
                         Px(r.median_px), Px(r.p90_px), r.count, Px(r.shift_px),
                         w.suspect[c] ? "  suspect" : (w.judged[c] ? "" : "  (not judged)"));
    }
  }
}

void PrintVerdicts(const SequenceCheck& check, const CalibrationCheckArgs& args, std::ostream& out) {
  const std::string calibration = args.calibration.empty() ? "<the rig's calibration file>" : args.calibration;
  const std::string checked = args.recording.empty() ? "--detections " + args.detections : "--recording " + args.recording;
  for (const CameraCheck& c : check.cameras) {
    if (!c.moved) continue;
    // Off from the start, the footage checked shows the camera where it is now.
    const std::string footage =
        c.against_rig ? checked : fmt::format("--recording|--detections <footage filmed after frame {}>", c.moved_at_frame);
    out << fmt::format("{}; recalibrate it with tcap calibrate extrinsics --from-people --calibration {} {} "
                       "--align-to {} --out <new calibration>\n",
                       DescribeMove(c), calibration, footage, calibration);
  }
}

void WriteJson(const std::string& path, const std::string& source, const SequenceCheck& check, int window_frames) {
  nlohmann::ordered_json j;
  j["source"] = source;
  j["frames"] = check.frames;
  j["window_frames"] = window_frames;
  j["moved"] = check.AnyMoved();
  for (size_t c = 0; c < check.cameras.size(); ++c) {
    const CameraCheck& s = check.cameras[c];
    nlohmann::ordered_json camera = {{"name", s.camera},         {"moved", s.moved},
                                     {"moved_at_frame", s.moved_at_frame}, {"against_rig", s.against_rig},
                                     {"before_px", s.before_px}, {"after_px", s.after_px},
                                     {"baseline_px", s.baseline_px}};
    for (const CheckWindow& w : check.windows) {
      const ResidualStats& r = w.cameras[c];
      camera["windows"].push_back({{"first_frame", w.first_frame}, {"last_frame", w.last_frame},
                                   {"frames", w.frames}, {"median_px", r.median_px}, {"p90_px", r.p90_px},
                                   {"count", r.count}, {"shift_px", r.shift_px}, {"shift", {r.shift.x(), r.shift.y()}},
                                   {"judged", bool(w.judged[c])}, {"suspect", bool(w.suspect[c])}});
    }
    j["cameras"].push_back(std::move(camera));
  }
  detail::CreateParentFolder(path);
  std::ofstream file(path);
  file << j.dump(2) << "\n";  // NaN (nothing measured) is written as null
  if (!file) throw IoError(path + ": cannot write the check (check the folder exists and is writable)");
}

}  // namespace

int RunCalibrationCheck(const CalibrationCheckArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const CheckInput input = LoadInput(args, err);
    CalibrationCheckOptions options;
    options.window_frames = args.window_frames;
    options.min_score = args.min_score;
    options.Validate();
    const std::string& source = args.recording.empty() ? args.detections : args.recording;
    out << fmt::format("tcap calibration check: {} cameras, {} frames of {}, windows of {} frames\n",
                       input.cameras.size(), input.frames.size(), source, options.window_frames);
    const SequenceCheck check = CheckSequence(input.cameras, input.layout, input.frame_ids, input.frames, options);
    PrintSummary(check, out);
    if (args.windows) PrintWindows(check, out);
    PrintVerdicts(check, args, out);
    if (!args.json.empty()) {
      WriteJson(args.json, source, check, options.window_frames);
      out << "wrote " << args.json << "\n";
    }
    if (!check.AnyMoved()) out << "every camera is consistent with the others\n";
    return check.AnyMoved() ? 1 : 0;
  } catch (const std::exception& e) {
    err << "tcap calibration check: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
