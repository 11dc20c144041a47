#include "fusion/tracking/person_track.h"

#include <limits>

namespace tcap {
namespace {
constexpr int kUnknownAge = std::numeric_limits<int>::max() / 2;
}

PersonTrack::PersonTrack(int id, const SkeletonLayout& layout, const AssociationOptions& options)
    : id_(id),
      parents_(layout.parents),
      kinematic_order_(KinematicOrder(layout)),
      position_(Eigen::Matrix3Xd::Zero(3, layout.joint_count())),
      velocity_(Eigen::Matrix3Xd::Zero(3, layout.joint_count())),
      quality_(Eigen::VectorXd::Zero(layout.joint_count())),
      joint_age_(layout.joint_count(), kUnknownAge),
      multi_view_age_(layout.joint_count(), kUnknownAge),
      filters_(layout.joint_count()),
      hold_frames_(options.joint_hold_frames),
      bones_(layout.joint_count(), options.bone_min_samples, options.bone_window, options.bone_relearn_frames) {}

bool PersonTrack::Knows(int joint) const { return joint_age_[joint] <= hold_frames_; }

void PersonTrack::Forget(int joint) {
  joint_age_[joint] = multi_view_age_[joint] = kUnknownAge;
  filters_[joint].Reset();
  velocity_.col(joint).setZero();
  quality_[joint] = 0;
}

void PersonTrack::RecordBones(const TriangulatedSkeleton& observed) {
  for (size_t j = 0; j < parents_.size(); ++j) {
    const int p = parents_[j];
    if (p < 0 || !MultiViewBone(observed, static_cast<int>(j), p)) continue;
    bones_.Record(static_cast<int>(j), (observed.position.col(j) - observed.position.col(p)).norm());
  }
}

PersonPrediction PersonTrack::Predict(const AssociationOptions& options) const {
  PersonPrediction p;
  p.id = id_;
  const int n = static_cast<int>(joint_age_.size());
  p.joints = position_;
  p.known.assign(n, false);
  for (int j = 0; j < n; ++j) {
    if (joint_age_[j] > options.joint_hold_frames) continue;
    p.known[j] = true;
    p.joints.col(j) += velocity_.col(j) * (missed_frames_ + 1);
  }
  return p;
}

void PersonTrack::Update(const TriangulatedSkeleton& observed, const AssociationOptions& options) {
  const double dt = 1.0 / options.frame_rate_hz;
  Eigen::Matrix3Xd displacement = Eigen::Matrix3Xd::Zero(3, position_.cols());
  for (int j : kinematic_order_) {
    int views = 0;
    for (const auto& row : observed.inlier) views += observed.valid[j] && row[j];
    if (views >= 2) multi_view_age_[j] = 0;
    else if (multi_view_age_[j] < kUnknownAge) ++multi_view_age_[j];
    const Eigen::Vector3d previous = position_.col(j);
    if (!observed.valid[j]) {
      if (joint_age_[j] < kUnknownAge) ++joint_age_[j];
      if (joint_age_[j] > options.joint_hold_frames) {
        filters_[j].Reset();
        velocity_.col(j).setZero();
      } else if (parents_[j] >= 0) {
        // Held: ride along with the parent, keeping the bone.
        displacement.col(j) = displacement.col(parents_[j]);
        position_.col(j) += displacement.col(j);
        velocity_.col(j) = velocity_.col(parents_[j]);
      }
      continue;
    }
    const bool continuing = joint_age_[j] <= options.joint_hold_frames;
    Eigen::Vector3d x = observed.position.col(j);
    if (!continuing) filters_[j].Reset();
    if (options.smoothing) x = filters_[j].Filter(x, dt * (continuing ? joint_age_[j] + 1 : 1), options.smoothing_filter);
    // Damped velocity: a single noisy frame should not throw the next prediction far.
    velocity_.col(j) = continuing ? Eigen::Vector3d(0.5 * (x - previous) / (joint_age_[j] + 1)) : Eigen::Vector3d::Zero();
    if (continuing) displacement.col(j) = x - previous;
    position_.col(j) = x;
    quality_[j] = observed.quality[j];
    joint_age_[j] = 0;
  }
  missed_frames_ = 0;
}

void PersonTrack::MergeFragment(const TriangulatedSkeleton& fragment) {
  for (size_t j = 0; j < joint_age_.size(); ++j) {
    if (!fragment.valid[j] || joint_age_[j] == 0) continue;
    filters_[j].Reset();
    velocity_.col(j).setZero();
    position_.col(j) = fragment.position.col(j);
    quality_[j] = fragment.quality[j];
    joint_age_[j] = 0;
  }
}

bool PersonTrack::Refine(int joint, const Eigen::Vector3d& position) {
  if (joint < 0 || joint >= static_cast<int>(joint_age_.size()) || joint_age_[joint] != 0 || missed_frames_ != 0 ||
      !position.allFinite()) {
    return false;
  }
  position_.col(joint) = position;
  filters_[joint].Correct(position);
  return true;
}

int PersonTrack::SharedJoints(const TriangulatedSkeleton& other) const {
  int shared = 0;
  for (size_t j = 0; j < joint_age_.size(); ++j) shared += Knows(static_cast<int>(j)) && other.valid[j];
  return shared;
}

bool PersonTrack::Adjoins(const TriangulatedSkeleton& other, const std::vector<std::pair<int, int>>& limbs,
                          double max_limb_length) const {
  int joins = 0;
  for (const auto& [a, b] : limbs) {
    for (const auto& [mine, theirs] : {std::pair{a, b}, std::pair{b, a}}) {
      if (!Knows(mine) || !other.valid[theirs] || Knows(theirs)) continue;
      if ((position_.col(mine) - other.position.col(theirs)).norm() > max_limb_length) return false;
      ++joins;
    }
  }
  return joins > 0;
}

void PersonTrack::MarkMissed() {
  ++missed_frames_;
  for (int& age : joint_age_)
    if (age < kUnknownAge) ++age;
  for (int& age : multi_view_age_)
    if (age < kUnknownAge) ++age;
}

Skeleton3D PersonTrack::Output() const {
  Skeleton3D s;
  s.id = id_;
  const int n = static_cast<int>(joint_age_.size());
  s.joints = Eigen::Matrix4Xd::Zero(4, n);
  for (int j = 0; j < n; ++j) {
    if (!Knows(static_cast<int>(j))) continue;
    s.joints.col(j).head<3>() = position_.col(j);
    const double q = std::max(0.05, quality_[j]);
    s.joints(3, j) = joint_age_[j] == 0 ? q : 0.5 * q;
  }
  return s;
}

Eigen::Vector3d PersonTrack::Centroid() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (size_t j = 0; j < joint_age_.size(); ++j) {
    if (joint_age_[j] >= kUnknownAge) continue;  // never seen; stale estimates still count
    sum += position_.col(j);
    ++count;
  }
  return count > 0 ? Eigen::Vector3d(sum / count) : sum;
}

double PersonTrack::MeanDistance(const TriangulatedSkeleton& other) const {
  double sum = 0;
  int count = 0;
  for (size_t j = 0; j < joint_age_.size(); ++j) {
    if (!Knows(static_cast<int>(j)) || !other.valid[j]) continue;
    sum += (position_.col(j) - other.position.col(j)).norm();
    ++count;
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::infinity();
}

}  // namespace tcap
