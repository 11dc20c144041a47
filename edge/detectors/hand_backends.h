#pragma once
/// @file The real hand backends of one edge together: the palm detector behind tracking
/// (TrackedHandDetector, the HandDetector) and one hand landmark network shared by the
/// keypoint detector (HandKeypointDetector) and the pose regressor (HandPoseRegressor), so
/// each hand box costs one set of forward passes. What ImageDetector (one image) and
/// CameraPartSource (a camera's frames) both run.

#include <string>

#include "edge/detectors/hand_landmark_keypoints.h"
#include "edge/detectors/hand_landmark_network.h"
#include "edge/detectors/hand_landmark_regressor.h"
#include "edge/detectors/hand_tracking.h"
#include "edge/detectors/palm_hand_detector.h"

namespace tcap {

/// Which hand networks run and how.
struct HandBackendOptions {
  std::string model_dir;       ///< the folder tcap models import wrote (required)
  std::string hands = "full";  ///< hand landmark network: "full" or "lite" (about 0.6 x the time)
  bool rotation_pass = true;   ///< HandLandmarkOptions::rotation_pass
  /// Search hand RoIs with the palm detector. Off, the RoI itself is the hand box
  /// (WholeRoiHandDetector): the palm pass is the largest cost of a searched RoI (about 30
  /// ms of a 2-core CPU), and the landmark network's presence score still rejects RoIs
  /// without a hand, but its crop is then as loose as the RoI.
  bool palm_detector = true;
  /// The palm model: "handdetect-128" (the exported 256 x 256 network imported at 128 x 128,
  /// models/recipes.json), "handdetect-192" or "handdetect" (256). In a hand RoI a palm is
  /// large (PalmDetectorOptions::roi_margin), and the coarse grid finds the hands the 256
  /// input finds on the test photos (palm_input_size_test.cc) in about 0.4 x the time.
  std::string palm_model = "handdetect-128";
  /// Track hands from frame to frame (HandLandmarkOptions::track, TrackedHandDetector):
  /// a tracked hand skips the palm detector and, mostly, the second landmark pass.
  bool track = true;
  /// How often RoIs without a tracked hand are searched (with track; without, every frame).
  HandTrackingOptions tracking;
  double min_hand_score = 0.5;        ///< hand presence below this: no keypoints, no regression
  double min_side_probability = 0.2;  ///< HandRegressorOptions::min_side_probability
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// The search of HandBackendOptions::palm_detector off: the RoI itself, score 0, as one box.
class WholeRoiHandDetector : public HandDetector {
 public:
  std::vector<DetectedBox> Detect(const ViewFrame& frame, const PixelBox& roi) override;
};

/// The loaded networks. Not thread safe: one instance per thread.
struct HandBackends {
  /// @throws std::invalid_argument for invalid options; std::runtime_error for a missing
  /// model, naming it and the fix.
  explicit HandBackends(const HandBackendOptions& options);

  PalmHandDetector palms;
  WholeRoiHandDetector whole_roi;
  HandLandmarkNetwork network;
  /// The HandDetector: tracked boxes, else the search (`palms`, or `whole_roi` with the
  /// palm detector off).
  TrackedHandDetector detector;
  HandLandmarkKeypointDetector keypoints;
  HandLandmarkPoseRegressor regressor;
};

}  // namespace tcap
