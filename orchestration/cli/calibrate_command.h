#pragma once
/// @file `tcap calibrate ...`: making a rig's calibration from what it filmed (calibration/):
/// `intrinsics`, one camera's K and distortion from checkerboard photos or a video
/// (calibration/intrinsics), `extrinsics --from-people`, the cameras' poses from the people
/// (calibration/extrinsics), and `sync`, the frame offsets between the cameras from the
/// detected people (calibration/sync/frame_offsets.h).

#include <ostream>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "orchestration/cli/command.h"

namespace CLI {
class App;
}  // namespace CLI

namespace tcap {

/// Arguments of RunCalibrateSync.
struct CalibrateSyncArgs {
  std::string calibration;  ///< the rig (any format LoadCalibration reads)
  std::string detections;   ///< folder of <camera>.txt or <camera>/*_keypoints.json (LoadDetectionStreams)
  int max_offset = 10;      ///< FrameOffsetOptions::max_offset
  double min_score = 0.5;   ///< FrameOffsetOptions::min_score
  std::string out;          ///< JSON file of the offsets (empty: none)
};

/// Estimates the cameras' frame offsets and prints one line per camera (offset, confidence,
/// agreement cost, overlapping cameras), a warning for each camera whose offset is not
/// trustworthy and why, and the offsets as `tcap process --offsets` and as a cluster
/// config's `offset:` take them; writes them as JSON to args.out when given:
/// {"offsets": {camera: frames}, "confidence": {camera: [0, 1]}}.
/// Returns 0, or 2 with the reason on `err` for bad input (unreadable calibration or
/// detections, invalid options, fewer than 2 cameras, unwritable output).
int RunCalibrateSync(const CalibrateSyncArgs& args, std::ostream& out, std::ostream& err);

/// Arguments of RunCalibrateIntrinsics.
struct CalibrateIntrinsicsArgs {
  std::string images;    ///< folder of photos (.jpg, .jpeg, .png, .bmp, .tif), sorted by name
  std::string video;     ///< or a video file
  int every = 0;         ///< video: every Nth frame (0: about 40 frames spread over the video)
  std::string board;     ///< ParseBoardSpec text
  std::string camera = "camera";  ///< the camera's name in the written calibration
  std::string out;       ///< calibration file to write (.json, .yml/.yaml/.xml, .toml; empty: none)
  std::string coverage;  ///< PNG of where the corners fell (empty: none)
};

/// Finds the board in every photo or sampled frame, calibrates (CalibrateIntrinsics) and
/// prints K, the distortion, the RMS and one line per view (used with its RMS, or why it
/// was left out); writes the camera (identity pose) to args.out and the coverage picture.
/// Returns 0, or 2 with the reason on `err` (unreadable input, bad board text, too few
/// usable views, unwritable output).
int RunCalibrateIntrinsics(const CalibrateIntrinsicsArgs& args, std::ostream& out, std::ostream& err);

/// Arguments of RunCalibrateExtrinsics: from the people (detections or recording) or from a
/// board (board with images or videos).
struct CalibrateExtrinsicsArgs {
  std::string calibration;     ///< the cameras' intrinsics (their poses are ignored)
  bool from_people = false;    ///< the command line chose the people (--from-people)
  std::string detections;      ///< synchronised detections (LoadDetectionStreams)
  std::string recording;       ///< or a tcap recording (tcap process, a cluster run) holding them
  std::string board;           ///< or a board (ParseBoardSpec text) filmed in ...
  std::string images;          ///< ... <images>/<camera>/ photos, matched across cameras by file name
  std::string videos;          ///< ... or <videos>/<camera>.<ext>, synchronised videos
  int every = 0;               ///< videos: every Nth frame (0: about 100 frames over the video)
  double person_height = 1.70; ///< PeopleExtrinsicsOptions::person_height
  double min_score = 0.6;      ///< PeopleExtrinsicsOptions::min_score
  bool refine_focal = false;   ///< PeopleExtrinsicsOptions / BoardExtrinsicsOptions::refine_focal
  std::string distance;        ///< "CAM_A:CAM_B:METRES": scale the rig to this measured distance (ScaleRigToDistance)
  std::string align_to;        ///< keep this calibration's world frame (AlignRig; empty: the people's)
  std::string compare;         ///< print rotation and centre errors against this calibration
  std::string out;             ///< calibration file to write
};

/// Poses the rig from the people (CalibrateExtrinsicsFromPeople) or from the board
/// (CalibrateExtrinsicsFromBoard) and prints per camera the reprojection RMS, what was kept
/// and rejected and its height; writes the rig to args.out.
/// Returns 0, or 2 with the reason on `err` (unreadable input, a camera that cannot be
/// posed, named with what to check).
int RunCalibrateExtrinsics(const CalibrateExtrinsicsArgs& args, std::ostream& out, std::ostream& err);

namespace detail {
/// Whether `path` has a photo's extension (.jpg, .jpeg, .png, .bmp, .tif, .tiff; any case).
bool IsPhoto(const std::string& path);
/// The board path of RunCalibrateExtrinsics (calibrate_board.cc): returns the posed rig.
std::vector<Camera> PoseRigFromBoard(const CalibrateExtrinsicsArgs& args, const std::vector<Camera>& intrinsics,
                                     std::ostream& out);
}  // namespace detail

/// Adds `calibrate intrinsics`, `calibrate extrinsics` and `calibrate sync` to `app`
/// (command.h).
void AddCalibrateCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
