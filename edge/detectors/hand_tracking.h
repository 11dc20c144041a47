#pragma once
/// @file Hand boxes from the previous frame (MediaPipe's tracking, Bazarevsky et al., 2020):
/// a hand RoI_alpha that holds a hand the landmark network found in the view's previous
/// frame gets that hand's box from its landmarks (HandLandmarkNetwork::TrackedBoxes), and
/// the palm detector, the largest cost per hand, runs only in RoIs that hold none. A hand
/// whose presence score drops below HandLandmarkOptions::track_min_score is not tracked
/// further, so the next frame searches its RoI again. A RoI searched in vain (no hand
/// confirmed by the landmark network) is searched again only every search_interval frames
/// (search_schedule.h).

#include <vector>

#include "edge/bootstrap/part_backends.h"
#include "edge/detectors/hand_landmark_network.h"
#include "edge/detectors/search_schedule.h"

namespace tcap {

/// How often RoIs without a tracked hand are searched.
struct HandTrackingOptions {
  /// A RoI where the search found no hand is searched again after this many frames (1:
  /// every frame). The RoI is followed from frame to frame by its overlap (IoU >
  /// roi_overlap) with the last one. A hand that comes into view is found up to
  /// search_interval - 1 frames late; the default halves the cost of RoIs without a hand.
  int search_interval = 2;
  double roi_overlap = 0.3;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// A HandDetector that prefers tracked hands to `detector`'s search. Not thread safe.
class TrackedHandDetector : public HandDetector {
 public:
  /// `detector` and `network` (the one that finds the landmarks of these boxes, whose
  /// memory is read) must outlive this detector.
  /// @throws std::invalid_argument for invalid options.
  TrackedHandDetector(HandDetector& detector, const HandLandmarkNetwork& network, HandTrackingOptions options = {});

  /// The tracked boxes whose centre lies in `roi`, highest score first; where there is
  /// none, what the detector finds in `roi`, or nothing when the RoI's search is not due.
  std::vector<DetectedBox> Detect(const ViewFrame& frame, const PixelBox& roi) override;

  /// Whether the last Detect() ran the detector (false: tracked, or the search not due).
  bool SearchedLastRoi() const override { return last_searched_; }
  int tracked_rois() const { return tracked_rois_; }    ///< RoIs answered from tracking so far
  int searched_rois() const { return searched_rois_; }  ///< RoIs the detector searched so far
  int skipped_rois() const { return skipped_rois_; }    ///< RoIs whose search was not due

 private:
  HandDetector* detector_;
  const HandLandmarkNetwork* network_;
  SearchSchedule schedule_;
  bool last_searched_ = false;
  int tracked_rois_ = 0, searched_rois_ = 0, skipped_rois_ = 0;
};

}  // namespace tcap
