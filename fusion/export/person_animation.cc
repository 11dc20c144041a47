#include "fusion/export/person_animation.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "common/geometry/camera.h"
#include "fusion/export/humanoid_joints.h"
#include "fusion/fitting/person_fitter.h"

namespace tcap::exporter {
namespace {

/// A frame's body parameters and where they came from.
struct FramePose {
  BodyModelParams params;
  PoseSource source = PoseSource::kFit;
};

/// The parameters of every frame of `track` that can be posed (nullopt where it cannot).
std::vector<std::optional<FramePose>> FrameParameters(const BodyModel& model, const PersonTrack& track,
                                                      const PersonAnimationOptions& options) {
  static const std::vector<Camera> kNoCameras;  // no hand or face observations: no views needed
  std::optional<PersonFitter> fitter;
  std::vector<std::optional<FramePose>> poses(track.frames.size());
  const BodyModelParams* previous = nullptr;
  for (size_t f = 0; f < track.frames.size(); ++f) {
    const PersonFrame& frame = track.frames[f];
    if (frame.fit) {
      poses[f] = FramePose{frame.fit->params, PoseSource::kFit};
    } else if (frame.skeleton && frame.skeleton->joints.cols() == 25) {
      if (!fitter) fitter.emplace(model, kNoCameras, options.fitting);
      PersonFitInput input;
      input.skeleton = &*frame.skeleton;
      input.previous = previous;
      poses[f] = FramePose{fitter->Fit(input).params, PoseSource::kSkeleton};
    }
    if (poses[f]) previous = &poses[f]->params;
  }
  return poses;
}

/// The person's shape: betas averaged over the posed frames, every other parameter zero.
BodyModelParams MeanShape(const std::vector<std::optional<FramePose>>& poses) {
  BodyModelParams shape;
  int count = 0;
  for (const std::optional<FramePose>& p : poses) {
    if (!p) continue;
    shape.betas += p->params.betas;
    ++count;
  }
  shape.betas /= count;
  return shape;
}

/// Rest point (model frame) of the model keypoint marking the tip of SMPL-X joint `joint`
/// (a third finger joint or a toe), or nullopt.
std::optional<ModelPoint> TipPoint(const ModelKeypoints& k, int joint) {
  // OpenPose hand order: thumb tip 4, index 8, middle 12, ring 16, pinky 20; SMPL-X's
  // fingers run index, middle, pinky, ring, thumb (3 joints each).
  static constexpr int kTipOfFinger[5] = {8, 12, 20, 16, 4};
  const bool left = joint < smplx::kRightHandFirstJoint;
  const int in_hand = joint - (left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint);
  const std::vector<ModelPoint>& hand = left ? k.left_hand : k.right_hand;
  if (joint == smplx::kLeftFoot && k.body25.size() == 25) return k.body25[19];   // LBigToe
  if (joint == smplx::kRightFoot && k.body25.size() == 25) return k.body25[22];  // RBigToe
  if (joint >= smplx::kLeftHandFirstJoint && in_hand % 3 == 2 && hand.size() == 21)
    return hand[kTipOfFinger[in_hand / 3]];
  return std::nullopt;
}

/// The exported joints at rest for `shape`, with their end sites.
std::vector<SkeletonJoint> RestSkeleton(const BodyModel& model, const BodyModelParams& shape) {
  const Eigen::Matrix3Xd rest = model.RestJoints(shape);
  const std::vector<HumanoidJoint>& humanoid = HumanoidJoints();
  std::vector<SkeletonJoint> joints(humanoid.size());
  std::vector<bool> has_child(humanoid.size(), false);
  for (size_t i = 0; i < humanoid.size(); ++i) {
    const HumanoidJoint& h = humanoid[i];
    joints[i].name = h.name;
    joints[i].parent = h.parent;
    joints[i].rest_offset = rest.col(h.smplx_joint);
    if (h.parent >= 0) {
      joints[i].rest_offset -= rest.col(humanoid[h.parent].smplx_joint);
      has_child[h.parent] = true;
    }
  }
  for (size_t i = 0; i < humanoid.size(); ++i) {
    if (has_child[i]) continue;
    const std::optional<ModelPoint> tip = TipPoint(model.keypoints(), humanoid[i].smplx_joint);
    joints[i].end_site = tip ? Eigen::Vector3d(model.Points(shape, {*tip}).col(0) - rest.col(humanoid[i].smplx_joint))
                             : joints[i].rest_offset;  // the head: its neck-to-head bone continued
  }
  return joints;
}

/// The world transforms of `pose` on the skeleton of `shape`, the root moved to the
/// pelvis the frame's own shape gives.
SkeletonPose PoseFrame(const BodyModel& model, const FramePose& pose, const BodyModelParams& shape) {
  BodyModelParams q = pose.params;
  q.betas = shape.betas;
  q.expression.setZero();  // the rest joints of RestSkeleton
  const PosedBody posed = model.Pose(q, false);
  const Eigen::Vector3d own_pelvis = model.RestJoints(pose.params).col(smplx::kPelvis) + pose.params.transl;
  const Eigen::Vector3d shift = own_pelvis - posed.joints.col(smplx::kPelvis);
  SkeletonPose out;
  out.source = pose.source;
  out.expression = pose.params.expression;
  for (const HumanoidJoint& h : HumanoidJoints()) {
    Eigen::Isometry3d world_from_joint = Eigen::Isometry3d::Identity();
    world_from_joint.linear() = posed.rotations[h.smplx_joint];
    world_from_joint.translation() = posed.joints.col(h.smplx_joint) + shift;
    out.world_from_joint.push_back(world_from_joint);
  }
  return out;
}

}  // namespace

void PersonAnimationOptions::Validate() const { fitting.Validate(); }

AnimatedSkeleton AnimatePerson(const BodyModel& model, const PersonTrack& track, double fps,
                               const PersonAnimationOptions& options) {
  if (!(fps > 0)) throw std::invalid_argument("AnimatePerson: fps must be > 0, found " + std::to_string(fps));
  options.Validate();
  const std::vector<std::optional<FramePose>> poses = FrameParameters(model, track, options);
  int first_posed = 0;
  while (first_posed < static_cast<int>(poses.size()) && !poses[first_posed]) ++first_posed;
  if (first_posed == static_cast<int>(poses.size()))
    throw std::invalid_argument("person " + std::to_string(track.id) +
                                ": no fitted body (smpl/) and no BODY_25 skeleton (keypoints3d/) in any frame: "
                                "nothing to pose");
  AnimatedSkeleton out;
  out.person_id = track.id;
  out.fps = fps;
  out.first_frame = track.first_frame;
  const BodyModelParams shape = MeanShape(poses);
  out.betas = shape.betas;
  out.joints = RestSkeleton(model, shape);
  const SkeletonPose first = PoseFrame(model, *poses[first_posed], shape);
  for (size_t f = 0; f < poses.size(); ++f) {
    if (poses[f]) {
      out.frames.push_back(static_cast<int>(f) == first_posed ? first : PoseFrame(model, *poses[f], shape));
    } else {
      out.frames.push_back(out.frames.empty() ? first : out.frames.back());
      out.frames.back().source = PoseSource::kHeld;
    }
  }
  return out;
}

}  // namespace tcap::exporter
