#pragma once
/// @file `tcap bench detectors`: the per-view latency of the edge's real networks
/// (ImageDetector: MoveNet, palm detector, hand landmarks + hand pose fit, dlib face) on a
/// photo of two people, so body + 4 hands + 2 faces, as one camera of a rig would see them.
/// Per network and in total, for both MoveNet sizes and both hand landmark networks, on 2
/// OpenCV threads and on 1, in two modes: "first", every run a first frame (no tracking;
/// median of the runs), and "video", the runs as consecutive frames of one camera, hands
/// and faces tracked from frame to frame (hand_tracking.h, DlibFaceOptions::track; mean
/// per frame, as the cost alternates by design between frames that search empty hand
/// RoIs and frames that do not).

#include <opencv2/core.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "edge/detectors/image_detector.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunBenchDetectors.
struct BenchDetectorsArgs {
  int repeats = 10;                     ///< timed runs per configuration (after one warm-up)
  std::string image;                    ///< a photo to use instead of the default two-person crop
  std::string models = "build/models";  ///< the folder tcap models import wrote
  /// Video rows: frames between searches of an empty hand or head RoI (HandTrackingOptions).
  int search_interval = HandTrackingOptions{}.search_interval;
  /// Where scripts/fetch_models.sh put @vladmandic/human's sample photos (the default image).
  std::string assets = "build/npm/node_modules/@vladmandic/human/assets";
};

/// The default image: two people of samples.jpg's group photo, head to feet (330 x 738 px).
/// A portrait crop: the 384 x 640 MoveNet letterboxes it to 172 x 384 px and finds only one
/// of the two (the other scores below MoveNetDecoderOptions::min_person_score), and framed
/// in a 16:9 view the 256 model loses her too; so the 256 rows are the 2-person figures.
/// @throws std::runtime_error naming the file and the fix when samples.jpg is absent.
cv::Mat TwoPersonCrop(const std::string& assets);

/// One configuration's medians.
struct DetectorBenchRow {
  std::string body, hands;
  int threads = 1;
  int people = 0, hands_found = 0, faces_found = 0;  ///< of the last run
  DetectorTimings median;                            ///< per column, over the repeats
  DetectorTimings mean;                              ///< per column, over the repeats
  double palm_passes = 0, hand_passes = 0;           ///< forward passes per run, mean over the repeats
};

/// Times `image` under `options` on `threads` OpenCV threads (restored afterwards).
DetectorBenchRow BenchDetectorConfig(const cv::Mat& image, const ImageDetectorOptions& options, int threads,
                                     int repeats);

/// Prints the table of every configuration. Returns 0, or 2 with a message naming the
/// missing image or model folder and the fix.
int RunBenchDetectors(const BenchDetectorsArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench detectors` under the `bench` subcommand (command.h).
void AddBenchDetectorsCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
