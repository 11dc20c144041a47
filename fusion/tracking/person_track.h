#pragma once
/// @file One tracked person: joint estimates over time, prediction, smoothing, lifetime.

#include <vector>

#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "fusion/association/association_options.h"
#include "fusion/association/skeleton_triangulation.h"
#include "fusion/association/track_assignment.h"
#include "fusion/tracking/bone_lengths.h"
#include "fusion/tracking/one_euro_filter.h"

namespace tcap {

/// A person followed across frames. Joints are smoothed with a 1-euro filter; a joint
/// without evidence is held for `joint_hold_frames` frames, carried rigidly with its
/// kinematic parent (so bones keep their length while the body moves), after which it is
/// unknown until seen again.
class PersonTrack {
 public:
  PersonTrack(int id, const SkeletonLayout& layout, const AssociationOptions& options);

  int id() const { return id_; }
  /// Frames since the person was last seen (0 = seen in the latest frame).
  int missed_frames() const { return missed_frames_; }
  /// Joints expected in the next frame, for the tracking edges.
  PersonPrediction Predict(const AssociationOptions& options) const;
  /// Takes this frame's triangulation of the person.
  void Update(const TriangulatedSkeleton& observed, const AssociationOptions& options);
  /// Frames since the joint was last triangulated from two or more views.
  int MultiViewAge(int joint) const { return multi_view_age_[joint]; }
  /// True when the joint has an estimate (seen now or held).
  bool Knows(int joint) const;
  /// The joint's latest estimate (meaningful when Knows(joint)).
  Eigen::Vector3d Position(int joint) const { return position_.col(joint); }
  /// The person's learnt bone lengths.
  const BoneLengths& bones() const { return bones_; }
  /// Learns bone lengths from this frame's joints seen in two or more views.
  void RecordBones(const TriangulatedSkeleton& observed);
  /// Reports a multi-view measurement of the bone ending at `joint` that its learnt length
  /// rejects by more than `tolerance` (BoneLengths::Contradict); true when it relearnt.
  bool ContradictBone(int joint, double length, double tolerance) { return bones_.Contradict(joint, length, tolerance); }
  /// Replaces this frame's estimate of `joint` by a better one of the same instant (the
  /// fitted body's wrist or head, from the hands and face; Zhang et al., ICCV 2021,
  /// Section 6): the next prediction and smoothing start from it. Only for a joint seen
  /// this frame; returns whether it was applied.
  bool Refine(int joint, const Eigen::Vector3d& position);
  /// Makes `joint` unknown at once, without holding it (another person holds that limb).
  void Forget(int joint);
  /// Records a frame without enough evidence for the person.
  void MarkMissed();
  /// The person's skeleton: confidence = triangulation quality for joints seen this frame,
  /// half of it for held joints, 0 for unknown ones.
  Skeleton3D Output() const;
  /// Mean of the last estimates of every joint ever seen: where the person was last, also
  /// long after they were lost (for re-identification).
  Eigen::Vector3d Centroid() const;
  /// Mean distance between this person's known joints and the valid joints of `other`
  /// (metres); infinity when they share no joint.
  double MeanDistance(const TriangulatedSkeleton& other) const;
  /// Adds joints observed this frame by a separate fragment of the same person (a 2D
  /// parse split in two); joints this frame already has are left alone.
  void MergeFragment(const TriangulatedSkeleton& fragment);
  /// Number of joints the track knows that `other` has valid too.
  int SharedJoints(const TriangulatedSkeleton& other) const;
  /// True when `other` could be the rest of this person: some limb joins a joint this
  /// track knows to a valid joint of `other`, and every such limb is shorter than
  /// `max_limb_length` (metres).
  bool Adjoins(const TriangulatedSkeleton& other, const std::vector<std::pair<int, int>>& limbs,
               double max_limb_length) const;
  /// Becomes `lost`, a person re-identified in this new track: takes its id and the bone
  /// lengths learnt for it.
  void TakeIdentity(const PersonTrack& lost) {
    id_ = lost.id_;
    bones_ = lost.bones_;
  }

 private:
  int id_;
  std::vector<int> parents_;          ///< the layout's kinematic parents
  std::vector<int> kinematic_order_;  ///< parents first
  int missed_frames_ = 0;
  Eigen::Matrix3Xd position_;
  Eigen::Matrix3Xd velocity_;  ///< metres per frame
  Eigen::VectorXd quality_;
  std::vector<int> joint_age_;  ///< frames since the joint was last triangulated
  std::vector<int> multi_view_age_;  ///< frames since it was last seen in two or more views
  std::vector<OneEuroFilter> filters_;
  int hold_frames_;  ///< AssociationOptions::joint_hold_frames
  BoneLengths bones_;
};

}  // namespace tcap
