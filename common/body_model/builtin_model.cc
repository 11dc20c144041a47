// Assembly of the built-in body model: runs the geometric builders (builtin_skeleton.cc,
// builtin_mesh.cc, builtin_hand.cc, builtin_face.cc) and turns them into SMPL-X-layout
// model data. The builders are not linear in the shape knobs (products of scales and
// lengths), so each shape direction is their central difference between beta_i = +1 and
// beta_i = -1: the model is the builders' linearization at betas = 0.

#include "common/body_model/builtin_model.h"

#include <Eigen/Geometry>

#include "common/body_model/builtin_internal.h"

namespace tcap {
namespace {

using namespace builtin_detail;

static_assert(builtin::kMarkerCount == builtin_detail::kMarkerCount);
static_assert(builtin::kFaceMarker == builtin_detail::kMarkerFace);
static_assert(builtin::kFingertipMarker == builtin_detail::kMarkerFingertip);
static_assert(builtin::kHeelMarker == builtin_detail::kMarkerHeel);
static_assert(builtin::kEyeMarker == builtin_detail::kMarkerEye && builtin::kEarMarker == builtin_detail::kMarkerEar);
static_assert(builtin::kBigToeMarker == kMarkerBigToe && builtin::kSmallToeMarker == kMarkerSmallToe);

/// The builders' output for one set of knob values.
struct Built {
  Skeleton skeleton;
  MeshBuild mesh;
};

/// Runs every builder at knob values `k` (before the stature scale).
Built BuildAt(const ShapeKnobs& k) {
  Built b;
  b.skeleton = BuildSkeleton(k);
  BuildBodyMesh(b.skeleton, k, &b.mesh);
  BuildHandMesh(b.skeleton, &b.mesh);
  BuildHeadMesh(b.skeleton, &b.mesh);
  return b;
}

/// Joints (3 x 55) and vertices (3 x V: mesh, then markers) after the stature scale.
struct Points {
  Eigen::Matrix3Xd joints;
  Eigen::Matrix3Xd vertices;
};

/// Collects the joints, mesh vertices and markers of `b`, scaled about the floor point.
Points Flatten(const Built& b, double stature_scale) {
  const std::vector<Eigen::Vector3d> markers = MarkerPositions(b.skeleton);
  const int mesh_count = static_cast<int>(b.mesh.vertices.size());
  Points p;
  p.joints = stature_scale * b.skeleton.joints;
  p.vertices.resize(3, mesh_count + static_cast<int>(markers.size()));
  for (int v = 0; v < mesh_count; ++v) p.vertices.col(v) = stature_scale * b.mesh.vertices[v];
  for (size_t m = 0; m < markers.size(); ++m) p.vertices.col(mesh_count + m) = stature_scale * markers[m];
  return p;
}

/// All points for some betas: the builders at the betas' knob values.
Points PointsAt(const Eigen::Matrix<double, smplx::kShapeCount, 1>& betas) {
  const ShapeKnobs k = KnobsFromBetas(betas);
  return Flatten(BuildAt(k), k.stature_scale);
}

/// A 3 x N matrix as a 3N column (rows 3 n + a).
Eigen::VectorXd Column(const Eigen::Matrix3Xd& m) { return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size()); }

/// The relaxed hand mean, SMPL-X hand order (15 joints x 3).
Eigen::Matrix<double, 45, 1> HandMean(int side, const Skeleton& s) {
  Eigen::Matrix<double, 45, 1> mean = Eigen::Matrix<double, 45, 1>::Zero();
  const int first = side == kLeft ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
  const double sg = SideSign(side);
  constexpr std::array<double, kFingerCount> kCurl = {1.0, 1.0, 1.05, 1.15, 1.25};  // more toward the pinky
  for (int f = 0; f < kFingerCount; ++f) {
    for (int seg = 0; seg < 3; ++seg) {
      const int j = FingerJoint(side, f, seg);
      Eigen::Vector3d axis_angle;
      if (f == 0) {
        // The thumb flexes toward the palm (-y): about its direction crossed with -y.
        const Eigen::Vector3d d = (s.fingertips[side][0] - s.joints.col(j)).normalized();
        axis_angle = Design::kRelaxedThumbFlexion[seg] * d.cross(-Eigen::Vector3d::UnitY()).normalized();
      } else {
        // Fingers along +-x curl toward -y: about -z for the left hand, +z for the right.
        axis_angle = Eigen::Vector3d(0.0, 0.0, -sg * kCurl[f] * Design::kRelaxedFingerFlexion[seg]);
      }
      mean.segment<3>(3 * (j - first)) = axis_angle;
    }
  }
  return mean;
}

/// The keypoint definitions (builtin_model.h) with markers from vertex `marker_begin` on.
ModelKeypoints Keypoints(int marker_begin) {
  const auto joint = [](int j) { return ModelPoint::Joint(j); };
  const auto marker = [&](int m) { return ModelPoint::Vertex(marker_begin + m); };
  ModelKeypoints k;
  using namespace smplx;
  k.body25 = {marker(kMarkerFace + 30), joint(kNeck),         joint(kRightShoulder),     joint(kRightElbow),
              joint(kRightWrist),       joint(kLeftShoulder), joint(kLeftElbow),         joint(kLeftWrist),
              joint(kPelvis),           joint(kRightHip),     joint(kRightKnee),         joint(kRightAnkle),
              joint(kLeftHip),          joint(kLeftKnee),     joint(kLeftAnkle),         marker(kMarkerEye + kRight),
              marker(kMarkerEye + kLeft), marker(kMarkerEar + kRight), marker(kMarkerEar + kLeft),
              marker(kMarkerBigToe + kLeft), marker(kMarkerSmallToe + kLeft), marker(kMarkerHeel + kLeft),
              marker(kMarkerBigToe + kRight), marker(kMarkerSmallToe + kRight), marker(kMarkerHeel + kRight)};
  for (int side : {kLeft, kRight}) {
    std::vector<ModelPoint>& hand = side == kLeft ? k.left_hand : k.right_hand;
    hand.push_back(joint(side == kLeft ? kLeftWrist : kRightWrist));
    for (int f = 0; f < kFingerCount; ++f) {
      for (int seg = 0; seg < 3; ++seg) hand.push_back(joint(FingerJoint(side, f, seg)));
      hand.push_back(marker(kMarkerFingertip + 5 * side + f));
    }
  }
  for (int i = 0; i < 68; ++i) k.face68.push_back(marker(kMarkerFace + i));
  return k;
}

}  // namespace

BodyModelData MakeBuiltinBodyModelData() {
  const Built nominal = BuildAt(ShapeKnobs{});
  const Points rest = Flatten(nominal, 1.0);
  const int mesh_count = static_cast<int>(nominal.mesh.vertices.size());
  const int V = static_cast<int>(rest.vertices.cols());

  BodyModelData d;
  d.name = "builtin";
  d.vertex_template = rest.vertices;
  d.joint_template = rest.joints;

  d.shape_dirs.resize(3 * V, smplx::kShapeCount);
  d.joint_shape_dirs.resize(3 * smplx::kJointCount, smplx::kShapeCount);
  for (int i = 0; i < smplx::kShapeCount; ++i) {
    Eigen::Matrix<double, smplx::kShapeCount, 1> betas = Eigen::Matrix<double, smplx::kShapeCount, 1>::Zero();
    betas(i) = 1.0;
    const Points plus = PointsAt(betas), minus = PointsAt(-betas);
    d.shape_dirs.col(i) = 0.5 * (Column(plus.vertices) - Column(minus.vertices));
    d.joint_shape_dirs.col(i) = 0.5 * (Column(plus.joints) - Column(minus.joints));
  }

  d.expression_dirs = Eigen::MatrixXd::Zero(3 * V, smplx::kExpressionCount);
  d.joint_expression_dirs = Eigen::MatrixXd::Zero(3 * smplx::kJointCount, smplx::kExpressionCount);
  for (int c = 0; c < smplx::kExpressionCount; ++c) {
    for (int i = 0; i < 68; ++i) {
      d.expression_dirs.block<3, 1>(3 * (mesh_count + kMarkerFace + i), c) = FaceExpressionOffset(c, i);
    }
  }

  d.skin = SkinMesh(nominal.skeleton, nominal.mesh);
  for (auto& s : MarkerSkin()) d.skin.push_back(std::move(s));

  d.faces.resize(3, static_cast<int>(nominal.mesh.faces.size()));
  for (size_t f = 0; f < nominal.mesh.faces.size(); ++f) d.faces.col(f) = nominal.mesh.faces[f];
  d.closed_mesh = true;  // builtin_mesh.cc builds closed tubes and caps and orients them outward

  d.left_hand_mean = HandMean(kLeft, nominal.skeleton);
  d.right_hand_mean = HandMean(kRight, nominal.skeleton);
  d.keypoints = Keypoints(mesh_count);
  return d;
}

const BodyModel& BuiltinBodyModel() {
  static const BodyModel model(MakeBuiltinBodyModelData());
  return model;
}

int BuiltinMarkerBegin() { return BuiltinBodyModel().vertex_count() - builtin::kMarkerCount; }

}  // namespace tcap
