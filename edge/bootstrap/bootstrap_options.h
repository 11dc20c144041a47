#pragma once
/// @file Options of hand and face bootstrapping on the edge (Zhang et al., ICCV 2021,
/// Section 4). Defaults are the paper's where it gives them.

namespace tcap {

/// How part proposals are made and filtered.
enum class BootstrapMode {
  /// RoI_alpha -> hand detector -> RoI_beta -> keypoints + regression -> zeta, xi ->
  /// double-check NMS (the paper).
  kDoubleCheck,
  /// One RoI per associated wrist (the RoI_alpha box itself), keypoints and regression on
  /// it, no detector and no NMS: the per-wrist crop of FrankMocap-style pipelines, the
  /// baseline the paper compares against.
  kPerWristBaseline,
};

/// Every threshold of bootstrapping.
struct BootstrapOptions {
  BootstrapMode mode = BootstrapMode::kDoubleCheck;
  double hand_radius_m = 0.15;   ///< R of RoI_alpha around the hand centre [paper]
  double face_radius_m = 0.15;   ///< R of RoI_alpha around the head centre [paper]
  /// The hand centre lies beyond the wrist along the forearm by this fraction of the
  /// forearm (about half a hand length: 0.09 m of a 0.26 m forearm).
  double hand_extrapolation = 0.35;
  double min_roi_px = 6.0;       ///< RoIs smaller than this (diameter, px) are skipped
  double nms_iou = 0.5;          ///< double-check NMS threshold [paper]
  double min_body_confidence = 0.05;  ///< 3D joints below this are unknown
  /// A proposal whose zeta + xi is below this is dropped before NMS (nothing agrees).
  double min_score = 0.05;
  /// Where the hand detector finds nothing in a RoI_alpha, propose the RoI_alpha itself
  /// (scored and filtered like the others): a detector miss then costs accuracy of the
  /// box, not the hand.
  bool fallback_to_roi_alpha = true;
  /// The zeta + xi a fallback proposal needs: a RoI_alpha is loose and may show someone
  /// else's hand, so both modalities and both scales must agree on it.
  double fallback_min_score = 1.0;

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

}  // namespace tcap
