#pragma once
/// @file 2D body detections of one frame: per-joint candidates and limb (PAF) scores.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/skeleton/layout.h"

namespace tcap {

/// The largest frame id anywhere in tcap: frames are numbered in 32-bit signed ints (the
/// nodes' frame counters, keypoints3d file names); 2^31 - 1 is 828 days at 30 Hz. Samples
/// off the wire and recordings with a larger (or negative) id are refused.
inline constexpr std::int64_t kMaxFrameId = 2147483647;

/// One 2D candidate of a joint in one view: a measured pixel and the detector's confidence.
struct JointCandidate {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double score = 0.0;
  /// Occupancy priors tau in [0, 1] from the visibility masks of the previous frame, one
  /// per person of ViewDetections::tau_person_ids (Zhang et al., ICCV 2021, Section 6);
  /// empty when the view has no masks.
  std::vector<float> tau;
};

/// The detector output of one camera for one frame, in a given SkeletonLayout.
/// `candidates[j]` lists the candidates of joint j (their order carries no meaning);
/// `pafs[k]` is the limb-k score matrix with one row per candidate of limb A and one
/// column per candidate of limb B (0 = no connection, larger = stronger).
struct ViewDetections {
  std::vector<std::vector<JointCandidate>> candidates;
  std::vector<Eigen::MatrixXd> pafs;
  /// The person ids the candidates' tau entries refer to (empty: no occupancy priors).
  std::vector<int> tau_person_ids;

  /// Empty detections shaped for a layout with the given joint and limb counts.
  static ViewDetections Empty(int joint_count, int limb_count) {
    ViewDetections d;
    d.candidates.resize(joint_count);
    d.pafs.resize(limb_count);
    return d;
  }
};

/// Why `detections` do not fit `layout` (one candidate list per joint, one PAF matrix per
/// limb, each PAF sized by its joints' candidate counts), or nothing when they do. The one
/// shape check of detections: the association graph, frame assembly and recordings use it.
std::optional<std::string> DetectionsShapeError(const ViewDetections& detections, const SkeletonLayout& layout);

/// Largest detection score or PAF entry accepted from outside (a file, a recording, a
/// sample off the wire); NaN and negative values are refused too.
inline constexpr double kMaxDetectionScore = 10.0;

/// The first value of `detections` outside what a detector gives, or nothing when all are
/// in range: a pixel that is not finite, a score or PAF entry outside [0,
/// kMaxDetectionScore], an occupancy prior outside [0, 1]. The one value check of detections
/// from outside: recordings and DDS samples use it (the text and OpenPose readers check as
/// they parse, to name the line). Call DetectionsShapeError first.
std::optional<std::string> DetectionsValueError(const ViewDetections& detections, const SkeletonLayout& layout);

/// All views of one frame, indexed like the camera rig.
using FrameDetections = std::vector<ViewDetections>;

/// The 2D detections a 3D person was built from: per view, a 3 x J matrix of the associated
/// candidate's (pixel x, pixel y, score), score 0 where the person has no candidate of that
/// joint in that view. The edge's hand and face RoIs start only where a wrist or head was
/// associated (Zhang et al., ICCV 2021, Eq. 1).
struct AssociatedDetections {
  int id = -1;
  std::vector<Eigen::Matrix3Xd> views;
};

/// A 3D skeleton: a persistent person id and, per joint, (x, y, z, confidence) in world
/// metres. Confidence 0 means "not estimated".
struct Skeleton3D {
  int id = -1;
  Eigen::Matrix4Xd joints;
};

}  // namespace tcap
