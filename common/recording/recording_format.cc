#include "common/recording/recording_format.h"

#include <stdexcept>

#include "common/io/camera_ranges.h"
#include "common/io/io_error.h"

namespace tcap {
namespace {

std::string Count(std::size_t n) { return std::to_string(n); }

/// Values of a regressed hand pose: 15 joints x axis-angle.
constexpr int kHandPoseValues = 45;

/// Whether `part` is one of the BodyPart enumerators (a cast integer may be anything).
bool KnownPart(BodyPart part) {
  return part == BodyPart::kLeftHand || part == BodyPart::kRightHand || part == BodyPart::kFace;
}

/// The message enumerator of a (known) part.
recording::PartKind PartToProto(BodyPart part) {
  switch (part) {
    case BodyPart::kLeftHand: return recording::PART_LEFT_HAND;
    case BodyPart::kRightHand: return recording::PART_RIGHT_HAND;
    case BodyPart::kFace: return recording::PART_FACE;
  }
  return recording::PART_FACE;  // unreachable: PartShapeError refuses unknown parts
}

}  // namespace

void CameraToProto(const Camera& camera, recording::Camera* out) {
  out->Clear();
  out->set_name(camera.name());
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out->add_k(camera.K()(r, c));
  const Eigen::Matrix<double, 3, 4> rt = camera.cam_from_world();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out->add_cam_from_world(rt(r, c));
  out->set_width(camera.width());
  out->set_height(camera.height());
  for (double d : camera.distortion()) out->add_distortion(d);
}

Camera CameraFromProto(const recording::Camera& in, const std::string& where) {
  const std::string ctx = where + ": camera '" + in.name() + "'";
  if (in.k_size() != 9) throw IoError(ctx + ": K has " + Count(in.k_size()) + " values, expected 9 (3x3 row-major)");
  if (in.cam_from_world_size() != 12) {
    throw IoError(ctx + ": cam_from_world has " + Count(in.cam_from_world_size()) +
                  " values, expected 12 (3x4 row-major)");
  }
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K(r, c) = in.k(3 * r + c);
  Eigen::Matrix<double, 3, 4> rt;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) rt(r, c) = in.cam_from_world(4 * r + c);
  try {
    Camera camera(in.name(), K, rt, in.width(), in.height(), {in.distortion().begin(), in.distortion().end()});
    CheckCameraRanges(camera, where);
    return camera;
  } catch (const std::invalid_argument& e) {
    throw IoError(ctx + ": " + e.what());
  }
}

void LayoutToProto(const SkeletonLayout& layout, recording::Layout* out) {
  out->Clear();
  out->set_name(layout.name);
  for (const auto& n : layout.joint_names) out->add_joint_names(n);
  for (int p : layout.parents) out->add_parents(p);
  for (const auto& [a, b] : layout.limbs) {
    recording::Limb* limb = out->add_limbs();
    limb->set_a(a);
    limb->set_b(b);
  }
  out->set_root(layout.root);
}

SkeletonLayout LayoutFromProto(const recording::Layout& in, const std::string& where) {
  SkeletonLayout layout;
  layout.name = in.name();
  layout.joint_names.assign(in.joint_names().begin(), in.joint_names().end());
  layout.parents.assign(in.parents().begin(), in.parents().end());
  for (const auto& limb : in.limbs()) layout.limbs.emplace_back(limb.a(), limb.b());
  layout.root = in.root();
  try {
    layout.Validate();
  } catch (const std::invalid_argument& e) {
    throw IoError(where + ": layout '" + layout.name + "': " + e.what());
  }
  // Code keyed on a built-in layout's name assumes its joints (BODY25 indices, ...).
  if (const SkeletonLayout* known = FindLayout(layout.name)) {
    if (layout.joint_names != known->joint_names || layout.parents != known->parents || layout.limbs != known->limbs ||
        layout.root != known->root) {
      throw IoError(where + ": layout '" + layout.name + "' has " + Count(layout.joint_count()) + " joints and " +
                    Count(layout.limb_count()) + " limbs, but the built-in " + known->name + " has " +
                    Count(known->joint_count()) + " and " + Count(known->limb_count()) +
                    " (a built-in name must carry the built-in layout)");
    }
  }
  return layout;
}

void ViewDetectionsToProto(const ViewDetections& detections, recording::BodyDetections* out) {
  out->clear_joints();
  out->clear_pafs();
  out->clear_tau_person_ids();
  for (int id : detections.tau_person_ids) out->add_tau_person_ids(id);
  for (const auto& joint : detections.candidates) {
    recording::JointCandidates* j = out->add_joints();
    j->mutable_candidates()->Reserve(static_cast<int>(joint.size()));
    for (const JointCandidate& c : joint) {
      recording::Candidate* pc = j->add_candidates();
      pc->set_x(c.pixel.x());
      pc->set_y(c.pixel.y());
      pc->set_score(c.score);
      for (float tau : c.tau) pc->add_tau(tau);
    }
  }
  for (const Eigen::MatrixXd& m : detections.pafs) {
    recording::Paf* paf = out->add_pafs();
    paf->set_rows(static_cast<std::uint32_t>(m.rows()));
    paf->set_cols(static_cast<std::uint32_t>(m.cols()));
    paf->mutable_values()->Reserve(static_cast<int>(m.size()));
    // Row-major regardless of Eigen's column-major storage, as the schema documents.
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) paf->add_values(m(r, c));
  }
}

ViewDetections ViewDetectionsFromProto(const recording::BodyDetections& in, const SkeletonLayout& layout,
                                       const std::string& where) {
  if (in.joints_size() != layout.joint_count()) {
    throw IoError(where + ": " + Count(in.joints_size()) + " joints, layout " + layout.name + " has " +
                  std::to_string(layout.joint_count()));
  }
  if (in.pafs_size() != layout.limb_count()) {
    throw IoError(where + ": " + Count(in.pafs_size()) + " PAF matrices, layout " + layout.name + " has " +
                  std::to_string(layout.limb_count()) + " limbs");
  }
  ViewDetections out = ViewDetections::Empty(layout.joint_count(), layout.limb_count());
  out.tau_person_ids.assign(in.tau_person_ids().begin(), in.tau_person_ids().end());
  for (int j = 0; j < layout.joint_count(); ++j) {
    const auto& src = in.joints(j).candidates();
    auto& dst = out.candidates[j];
    dst.resize(src.size());
    for (int i = 0; i < src.size(); ++i) {
      dst[i].pixel = Eigen::Vector2d(src[i].x(), src[i].y());
      dst[i].score = src[i].score();
      // float, as on the wire; the range [0, 1] is checked with the other values below.
      for (double t : src[i].tau()) dst[i].tau.push_back(static_cast<float>(t));
    }
  }
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    const recording::Paf& paf = in.pafs(k);
    const std::size_t rows = out.candidates[a].size(), cols = out.candidates[b].size();
    if (paf.rows() != rows || paf.cols() != cols || static_cast<std::size_t>(paf.values_size()) != rows * cols) {
      throw IoError(where + ": PAF " + std::to_string(k) + " (" + layout.joint_names[a] + "-" + layout.joint_names[b] +
                    ") is " + std::to_string(paf.rows()) + "x" + std::to_string(paf.cols()) + " with " +
                    Count(paf.values_size()) + " values, expected " + Count(rows) + "x" + Count(cols) +
                    " from the candidate counts");
    }
    Eigen::MatrixXd& m = out.pafs[k];
    m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c)
        m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = paf.values(static_cast<int>(r * cols + c));
  }
  if (const auto error = DetectionsShapeError(out, layout)) throw IoError(where + ": " + *error);
  if (const auto error = DetectionsValueError(out, layout)) throw IoError(where + ": " + *error);
  return out;
}

void SkeletonToProto(const Skeleton3D& skeleton, recording::Person* out) {
  out->Clear();
  out->set_id(skeleton.id);
  out->mutable_joints()->Reserve(static_cast<int>(skeleton.joints.cols()));
  for (Eigen::Index j = 0; j < skeleton.joints.cols(); ++j) {
    recording::Joint3D* joint = out->add_joints();
    joint->set_x(skeleton.joints(0, j));
    joint->set_y(skeleton.joints(1, j));
    joint->set_z(skeleton.joints(2, j));
    joint->set_confidence(skeleton.joints(3, j));
  }
}

Skeleton3D SkeletonFromProto(const recording::Person& in) {
  Skeleton3D s;
  s.id = in.id();
  s.joints.resize(4, in.joints_size());
  for (int j = 0; j < in.joints_size(); ++j) {
    const recording::Joint3D& p = in.joints(j);
    s.joints.col(j) << p.x(), p.y(), p.z(), p.confidence();
  }
  return s;
}

std::optional<std::string> PartShapeError(const PartObservation& part) {
  if (!KnownPart(part.part)) return "part kind " + std::to_string(static_cast<int>(part.part)) + " is not a BodyPart";
  const int expected = BodyPartKeypointCount(part.part);
  if (part.keypoints.cols() != expected) {
    return std::string(BodyPartName(part.part)) + " keypoints: " + std::to_string(part.keypoints.cols()) +
           " keypoints, expected " + std::to_string(expected);
  }
  if (part.regressed_pose.size() != 0 && part.regressed_pose.size() != kHandPoseValues) {
    return std::string(BodyPartName(part.part)) + " regressed_pose: " + std::to_string(part.regressed_pose.size()) +
           " values, expected " + std::to_string(kHandPoseValues) + " or none";
  }
  return std::nullopt;
}

void PartObservationToProto(const PartObservation& part, recording::PartObservation* out) {
  out->Clear();
  out->set_person_id(part.person_id);
  out->set_part(PartToProto(part.part));
  recording::PixelBox* box = out->mutable_box();
  box->set_x(part.box.x);
  box->set_y(part.box.y);
  box->set_width(part.box.width);
  box->set_height(part.box.height);
  out->mutable_keypoints()->Reserve(static_cast<int>(part.keypoints.cols()));
  for (Eigen::Index k = 0; k < part.keypoints.cols(); ++k) {
    recording::Keypoint2D* kp = out->add_keypoints();
    kp->set_x(part.keypoints(0, k));
    kp->set_y(part.keypoints(1, k));
    kp->set_confidence(part.keypoints(2, k));
  }
  for (Eigen::Index i = 0; i < part.regressed_pose.size(); ++i) out->add_regressed_pose(part.regressed_pose(i));
  for (int i = 0; i < 3; ++i) out->add_regressed_orientation(part.regressed_orientation(i));
  out->set_zeta(part.zeta);
  out->set_xi(part.xi);
}

PartObservation PartObservationFromProto(const recording::PartObservation& in, int view, const std::string& where) {
  PartObservation out;
  out.view = view;
  out.person_id = in.person_id();
  switch (in.part()) {
    case recording::PART_LEFT_HAND: out.part = BodyPart::kLeftHand; break;
    case recording::PART_RIGHT_HAND: out.part = BodyPart::kRightHand; break;
    case recording::PART_FACE: out.part = BodyPart::kFace; break;
    default:
      throw IoError(where + ": part: kind " + std::to_string(static_cast<int>(in.part())) +
                    " is not PART_LEFT_HAND, PART_RIGHT_HAND or PART_FACE");
  }
  const std::string name(BodyPartName(out.part));
  const int expected = BodyPartKeypointCount(out.part);
  if (in.keypoints_size() != expected) {
    throw IoError(where + ": " + name + " keypoints: " + Count(in.keypoints_size()) + " keypoints, expected " +
                  std::to_string(expected));
  }
  if (in.regressed_pose_size() != 0 && in.regressed_pose_size() != kHandPoseValues) {
    throw IoError(where + ": " + name + " regressed_pose: " + Count(in.regressed_pose_size()) + " values, expected " +
                  std::to_string(kHandPoseValues) + " or none");
  }
  if (in.regressed_orientation_size() != 0 && in.regressed_orientation_size() != 3) {
    throw IoError(where + ": " + name + " regressed_orientation: " + Count(in.regressed_orientation_size()) +
                  " values, expected 3 (axis-angle) or none");
  }
  out.box = PixelBox{in.box().x(), in.box().y(), in.box().width(), in.box().height()};
  out.keypoints.resize(3, expected);
  for (int k = 0; k < expected; ++k) {
    const recording::Keypoint2D& kp = in.keypoints(k);
    out.keypoints.col(k) << kp.x(), kp.y(), kp.confidence();
  }
  out.regressed_pose.resize(in.regressed_pose_size());
  for (int i = 0; i < in.regressed_pose_size(); ++i) out.regressed_pose(i) = in.regressed_pose(i);
  if (in.regressed_orientation_size() == 3) {
    out.regressed_orientation << in.regressed_orientation(0), in.regressed_orientation(1), in.regressed_orientation(2);
  }
  out.zeta = in.zeta();
  out.xi = in.xi();
  return out;
}

}  // namespace tcap
