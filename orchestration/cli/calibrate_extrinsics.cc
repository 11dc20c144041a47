// `tcap calibrate extrinsics --from-people` (declared in calibrate_command.h): the rig's
// poses from its recorded detections (CalibrateExtrinsicsFromPeople), or from a board
// (calibrate_board.cc).
#include <fmt/format.h>

#include <exception>
#include <regex>
#include <stdexcept>
#include <vector>

#include "calibration/extrinsics/extrinsics_from_people.h"
#include "calibration/extrinsics/rig_comparison.h"
#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "common/recording/recording_reader.h"
#include "orchestration/cli/calibrate_command.h"
#include "orchestration/process/recorded_sequence.h"

namespace tcap {
namespace {

void PrintComparison(const std::vector<Camera>& rig, const std::string& path, std::ostream& out) {
  const std::vector<Camera> reference = LoadCalibration(path);
  const RigComparison cmp = CompareRigs(rig, reference);
  out << fmt::format("against {} (similarity, scale {:.4f}):\n", path, cmp.scale);
  for (size_t c = 0; c < rig.size(); ++c)
    out << fmt::format("  {:<12} rotation {:.2f} deg, centre {:.1f} cm\n", rig[c].name(), cmp.rotation_deg[c],
                       100 * cmp.centre_m[c]);
}

/// The rig scaled to "CAM_A:CAM_B:METRES" (ScaleRigToDistance).
std::vector<Camera> ScaledToDistance(const std::vector<Camera>& rig, const std::string& text, std::ostream& out) {
  static const std::regex form(R"(([^:]+):([^:]+):([0-9]*\.?[0-9]+))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw std::invalid_argument("--distance \"" + text + "\": expected CAM_A:CAM_B:METRES, e.g. cam01:cam02:3.25");
  double scale = 1.0;
  std::vector<Camera> scaled = ScaleRigToDistance(rig, m[1], m[2], std::stod(m[3]), &scale);
  out << fmt::format("scaled by {:.4f}: cameras {} and {} {:.3f} m apart\n", scale, m[1].str(), m[2].str(),
                     std::stod(m[3]));
  return scaled;
}

/// The detections as one stream per camera: from the folder, or from the recording's frames
/// (whose cameras must be those of the calibration, by name and order).
std::vector<std::vector<ViewDetections>> Streams(const CalibrateExtrinsicsArgs& args,
                                                 const std::vector<Camera>& cameras) {
  if (args.recording.empty()) return LoadDetectionStreams(args.detections, cameras);
  const RecordingSequence recording = ReadRecordingSequence(args.recording);
  CheckRecordingCameras(args.recording, recording.cameras, args.calibration, cameras);
  std::vector<std::vector<ViewDetections>> streams(cameras.size());
  for (const FrameDetections& frame : recording.frames)
    for (size_t c = 0; c < cameras.size() && c < frame.size(); ++c) streams[c].push_back(frame[c]);
  return streams;
}

std::vector<Camera> PoseRigFromPeople(const CalibrateExtrinsicsArgs& args, const std::vector<Camera>& intrinsics,
                                      std::ostream& out) {
  if (args.recording.empty() == args.detections.empty())
    throw std::invalid_argument("give either --detections or --recording");
  const auto streams = Streams(args, intrinsics);
  PeopleExtrinsicsOptions options;
  options.person_height = args.person_height;
  options.min_score = args.min_score;
  options.refine_focal = args.refine_focal;
  out << fmt::format("tcap calibrate extrinsics: {} cameras from the people in {} (people {:.2f} m tall)\n",
                     intrinsics.size(), args.recording.empty() ? args.detections : args.recording,
                     args.person_height);
  const PeopleExtrinsics result = CalibrateExtrinsicsFromPeople(intrinsics, streams, options);
  out << fmt::format("{:<12} {:>9} {:>9} {:>9} {:>12}\n", "camera", "rms (px)", "kept", "rejected", "height (m)");
  for (size_t c = 0; c < result.cameras.size(); ++c)
    out << fmt::format("{:<12} {:>9.2f} {:>9} {:>9} {:>12.2f}\n", result.cameras[c].name(), result.rms_px[c],
                       result.observations[c], result.rejected[c], result.cameras[c].center().z());
  out << fmt::format("{} keypoints in the bundle adjustment; world: z up, floor at z = 0\n", result.points);
  return result.cameras;
}

}  // namespace

int RunCalibrateExtrinsics(const CalibrateExtrinsicsArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const std::vector<Camera> intrinsics = LoadCalibration(args.calibration);
    std::vector<Camera> rig = args.board.empty() ? PoseRigFromPeople(args, intrinsics, out)
                                                 : detail::PoseRigFromBoard(args, intrinsics, out);
    if (args.refine_focal)
      for (size_t c = 0; c < rig.size(); ++c)
        out << fmt::format("  {:<12} focal {:.1f} -> {:.1f} px ({:+.2f} %)\n", rig[c].name(), intrinsics[c].K()(0, 0),
                           rig[c].K()(0, 0), 100 * (rig[c].K()(0, 0) / intrinsics[c].K()(0, 0) - 1));
    if (!args.distance.empty()) rig = ScaledToDistance(rig, args.distance, out);
    if (!args.align_to.empty()) {
      rig = AlignRig(rig, LoadCalibration(args.align_to));
      out << "aligned to the world of " << args.align_to << "\n";
    }
    if (!args.compare.empty()) PrintComparison(rig, args.compare, out);
    if (!args.out.empty()) {
      SaveCalibration(args.out, rig);
      out << "wrote " << args.out << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    err << "tcap calibrate extrinsics: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
