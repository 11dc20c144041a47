#pragma once
/// @file `tcap detect IMAGE --out overlay.png`: runs the edge's networks on one image
/// (ImageDetector, edge/detectors/image_detector.h) and draws what they found: bodies
/// (COCO-17 skeleton and joints), hand boxes with their 21 keypoints, head RoIs, face boxes
/// with their 68 landmarks. Prints one line per person and the milliseconds per network.

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>
#include <ostream>
#include <string>

#include "edge/detectors/image_detector.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunDetect.
struct DetectArgs {
  std::string image;                 ///< the photo (any format OpenCV reads)
  std::string out;                   ///< the overlay PNG to write
  std::string models = "build/models";  ///< the folder tcap models import wrote
  std::string body = "256";          ///< MoveNet input: 256 or 384x640
  std::string hands = "full";        ///< hand landmark network: full or lite
  bool rotation_pass = true;
  bool palm_detector = true;         ///< ImageDetectorOptions::palm_detector
  bool faces = true;
  std::string json;                  ///< also write the detections as JSON here (empty: no)
};

/// `image` with `found` drawn on it (a copy, 8-bit BGR).
cv::Mat DrawDetections(const cv::Mat& image, const ImageDetections& found);

/// The detections as JSON: {"people": [{"score", "box", "keypoints" (17 x [x, y, score]),
/// "hand_rois", "head_roi", "hands": [{"side", "box", "palm_score", "hand_score",
/// "right_hand_probability", "keypoints" (21 x [x, y, c]), "pose" (45), "orientation" (3)}],
/// "face": {"box", "landmarks" (68 x [x, y, c])} or null}], "timings_ms": {...}}.
/// Boxes are [x, y, width, height] in image pixels.
nlohmann::json DetectionsJson(const ImageDetections& found);

/// One line about `person` (index `i`): score, box, joints found, hands, face.
std::string PersonSummary(int i, const ImagePerson& person);
/// One line of `timings`.
std::string TimingsSummary(const DetectorTimings& timings);

/// Runs the command. Returns 0, or 2 with a message on `err` for a missing or unreadable
/// image, a missing model folder (naming it and the fix: scripts/fetch_models.sh and tcap
/// models import), invalid options or an overlay that cannot be written.
int RunDetect(const DetectArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap detect` (command.h).
void AddDetectCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
