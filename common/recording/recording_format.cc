#include "common/recording/recording_format.h"

#include <stdexcept>

#include "common/io/io_error.h"

namespace tcap {
namespace {

std::string Count(std::size_t n) { return std::to_string(n); }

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
    return Camera(in.name(), K, rt, in.width(), in.height(), {in.distortion().begin(), in.distortion().end()});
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
  return layout;
}

void ViewDetectionsToProto(const ViewDetections& detections, recording::BodyDetections* out) {
  out->clear_joints();
  out->clear_pafs();
  for (const auto& joint : detections.candidates) {
    recording::JointCandidates* j = out->add_joints();
    j->mutable_candidates()->Reserve(static_cast<int>(joint.size()));
    for (const JointCandidate& c : joint) {
      recording::Candidate* pc = j->add_candidates();
      pc->set_x(c.pixel.x());
      pc->set_y(c.pixel.y());
      pc->set_score(c.score);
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
  for (int j = 0; j < layout.joint_count(); ++j) {
    const auto& src = in.joints(j).candidates();
    auto& dst = out.candidates[j];
    dst.resize(src.size());
    for (int i = 0; i < src.size(); ++i) {
      dst[i].pixel = Eigen::Vector2d(src[i].x(), src[i].y());
      dst[i].score = src[i].score();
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

}  // namespace tcap
