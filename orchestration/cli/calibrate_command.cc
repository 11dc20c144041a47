#include "orchestration/nodes/option_checks.h"
#include "orchestration/cli/calibrate_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "calibration/sync/frame_offsets.h"
#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"

namespace tcap {
namespace {

/// Below this the offset is reported as a guess: the camera's cost curve has a rival minimum.
constexpr double kLowConfidence = 0.3;

void PrintOffsets(const std::vector<Camera>& cameras, const std::vector<size_t>& frames, const FrameOffsets& r,
                  std::ostream& out) {
  out << fmt::format("{:<12} {:>7} {:>7} {:>11} {:>10} {:>9}\n", "camera", "frames", "offset", "confidence",
                     "cost (cm)", "overlaps");
  for (size_t c = 0; c < cameras.size(); ++c) {
    out << fmt::format("{:<12} {:>7} {:>7} {:>11.2f} {:>10.1f} {:>9}\n", cameras[c].name(), frames[c], r.offsets[c],
                       r.confidence[c], 100.0 * r.cost[c], r.overlapping_cameras[c]);
  }
  for (size_t c = 0; c < cameras.size(); ++c) {
    if (r.overlapping_cameras[c] == 0) {
      out << fmt::format("warning: camera \"{}\" shares too few confident keypoints with any other camera, so its "
                         "offset is unknown (left at {}): check that it sees the people the others see\n",
                         cameras[c].name(), r.offsets[c]);
    } else if (r.confidence[c] < kLowConfidence) {
      out << fmt::format("warning: camera \"{}\": offset {} is uncertain (confidence {:.2f}): another offset agrees "
                         "almost as well; record more motion, or widen --max-offset if it sits at the edge\n",
                         cameras[c].name(), r.offsets[c], r.confidence[c]);
    }
  }
  std::string list, yaml;
  for (size_t c = 0; c < cameras.size(); ++c) {
    list += (c ? "," : "") + std::to_string(r.offsets[c]);
    yaml += fmt::format("  - {{id: {}, source: {{..., offset: {}}}}}\n", cameras[c].name(), r.offsets[c]);
  }
  out << "tcap process: --offsets " << list << "\n";
  out << "cluster config (each camera's source.offset):\n" << yaml;
}

void WriteOffsets(const std::string& path, const std::vector<Camera>& cameras, const FrameOffsets& r) {
  nlohmann::ordered_json j;
  for (size_t c = 0; c < cameras.size(); ++c) {
    j["offsets"][cameras[c].name()] = r.offsets[c];
    j["confidence"][cameras[c].name()] = r.confidence[c];
  }
  detail::CreateParentFolder(path);
  std::ofstream file(path);
  file << j.dump(2) << "\n";
  if (!file) throw IoError(path + ": cannot write the offsets (check the folder exists and is writable)");
}

}  // namespace

int RunCalibrateSync(const CalibrateSyncArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const std::vector<Camera> cameras = LoadCalibration(args.calibration);
    const std::vector<std::vector<ViewDetections>> streams = LoadDetectionStreams(args.detections, cameras);
    FrameOffsetOptions options;
    options.max_offset = args.max_offset;
    options.min_score = args.min_score;
    std::vector<size_t> frames;
    for (const auto& s : streams) frames.push_back(s.size());
    out << fmt::format("tcap calibrate sync: {} cameras, offsets searched within {} frames of camera \"{}\"\n",
                       cameras.size(), args.max_offset, cameras.empty() ? "" : cameras[0].name());
    const FrameOffsets result = EstimateFrameOffsets(cameras, streams, options);
    PrintOffsets(cameras, frames, result, out);
    if (!args.out.empty()) {
      WriteOffsets(args.out, cameras, result);
      out << "wrote " << args.out << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    err << "tcap calibrate sync: " << e.what() << "\n";
    return 2;
  }
}

namespace {

void AddIntrinsicsCommand(CLI::App& calibrate, CommandAction* action) {
  auto args = std::make_shared<CalibrateIntrinsicsArgs>();
  CLI::App* cmd = calibrate.add_subcommand("intrinsics", "One camera's K and lens distortion from photos or a video of a board");
  auto* images = cmd->add_option("--images", args->images, "Folder of photos of the board")->check(CLI::ExistingDirectory);
  auto* video = cmd->add_option("--video", args->video, "Or a video of the board")->check(CLI::ExistingFile);
  images->excludes(video);
  cmd->add_option("--every", args->every, "Video: use every Nth frame (default: about 40 frames over the video)");
  cmd->add_option("--board", args->board,
                  "checkerboard:COLSxROWS:SQUARE (inner corners, square side in metres or 60mm) or "
                  "charuco:SQUARESXxSQUARESY:SQUARE:MARKER[:DICT] (squares, as OpenCV counts them)")
      ->required();
  cmd->add_option("--camera", args->camera, "The camera's name in the written calibration")->capture_default_str();
  cmd->add_option("--out", args->out, "Calibration file to write (.json, .yml/.yaml/.xml or .toml)");
  cmd->add_option("--coverage", args->coverage, "PNG of where the board's corners fell in the image");
  cmd->callback([args, action] { *action = [args] {
      if (!args->out.empty()) CheckOutputFile(args->out, "--out");
      return RunCalibrateIntrinsics(*args, std::cout, std::cerr);
    }; });
}

void AddExtrinsicsCommand(CLI::App& calibrate, CommandAction* action) {
  auto args = std::make_shared<CalibrateExtrinsicsArgs>();
  CLI::App* cmd = calibrate.add_subcommand("extrinsics", "The cameras' poses from the people they filmed, or from a board");
  auto* from_people = cmd->add_flag("--from-people", args->from_people, "Calibrate from people's body keypoints (no board)");
  auto* board = cmd->add_option("--board", args->board,
                                "Or from a board seen by pairs of cameras: checkerboard:COLSxROWS:SQUARE (inner corners) "
                                "or charuco:SQUARESXxSQUARESY:SQUARE:MARKER[:DICT]");
  from_people->excludes(board);
  cmd->add_option("--calibration", args->calibration, "The cameras' intrinsics (any calibration format; poses ignored)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* detections = cmd->add_option(
                           "--detections", args->detections,
                           "People: synchronised detections, <camera>.txt (4D-association) or <camera>/*_keypoints.json")
                       ->check(CLI::ExistingDirectory);
  cmd->add_option("--recording", args->recording, "People: or a tcap recording holding them (tcap process's run.tcaprec)")
      ->check(CLI::ExistingFile)
      ->excludes(detections);
  auto* images = cmd->add_option("--images", args->images,
                                 "Board: folder of <camera>/ photo folders, one capture per file name")
                     ->check(CLI::ExistingDirectory);
  cmd->add_option("--videos", args->videos, "Board: or folder of synchronised <camera>.mp4 (any extension)")
      ->check(CLI::ExistingDirectory)
      ->excludes(images);
  cmd->add_option("--every", args->every, "Board videos: use every Nth frame (default: about 100 frames)");
  cmd->add_option("--person-height", args->person_height, "People: their height (m), for the metric scale")
      ->check(FiniteRange(0.5, 2.5))->capture_default_str();
  cmd->add_option("--min-score", args->min_score, "People: detector score a keypoint needs")
      ->check(FiniteRange(0, 1))->capture_default_str();
  cmd->add_option("--distance", args->distance,
                  "CAM_A:CAM_B:METRES, a measured distance between two cameras' centres: metric scale from it instead "
                  "of the people's height");
  cmd->add_flag("--refine-focal", args->refine_focal,
                "Refine each camera's focal length in the bundle adjustment too (principal point and distortion kept)");
  cmd->add_option("--align-to", args->align_to, "Keep the world frame and units of this calibration")
      ->check(CLI::ExistingFile);
  cmd->add_option("--compare", args->compare, "Print rotation and centre errors against this calibration")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Calibration file to write (.json, .yml/.yaml/.xml or .toml)");
  cmd->callback([args, action] {
    if (!args->from_people && args->board.empty())
      throw CLI::ValidationError("extrinsics", "give --from-people or --board");
    *action = [args] {
      if (!args->out.empty()) CheckOutputFile(args->out, "--out");
      return RunCalibrateExtrinsics(*args, std::cout, std::cerr);
    };
  });
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, CommandAction* action) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "Calibrate a rig from what it filmed");
  calibrate->require_subcommand(1);
  AddIntrinsicsCommand(*calibrate, action);
  AddExtrinsicsCommand(*calibrate, action);
  auto args = std::make_shared<CalibrateSyncArgs>();
  CLI::App* sync = calibrate->add_subcommand(
      "sync", "Frame offsets between the cameras from the detected people's motion (rig frame f = camera frame f + offset)");
  sync->add_option("--calibration", args->calibration, "The rig's calibration (any format tcap reads)")
      ->required()
      ->check(CLI::ExistingFile);
  sync->add_option("--detections", args->detections,
                   "Folder of detections: <camera>.txt (4D-association) or <camera>/*_keypoints.json (OpenPose)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sync->add_option("--max-offset", args->max_offset, "Largest offset searched from the first camera, each way (frames)")
      ->capture_default_str();
  sync->add_option("--min-score", args->min_score, "Detector score a keypoint needs to be used")
      ->check(FiniteRange(0, 1))->capture_default_str();
  sync->add_option("--out", args->out, "Also write the offsets as JSON to this file");
  sync->callback([args, action] { *action = [args] {
      if (!args->out.empty()) CheckOutputFile(args->out, "--out");
      return RunCalibrateSync(*args, std::cout, std::cerr);
    }; });
}

}  // namespace tcap
