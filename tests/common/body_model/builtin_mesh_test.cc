// Tests of the built-in body model's mesh: a closed, consistently outward-facing surface
// that encloses the skeleton, does not hide the keypoints a camera in front (or behind)
// would see, and does not tear when the big joints bend.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include "common/body_model/builtin_model.h"

namespace tcap {
namespace {

using Eigen::Vector3d;

const BodyModel& Model() { return BuiltinBodyModel(); }
int MeshCount() { return BuiltinMarkerBegin(); }
Eigen::Matrix3Xd Mesh(const BodyModelParams& p) { return Model().Pose(p).vertices.leftCols(MeshCount()); }

BodyModelParams WithBeta(int i, double value) {
  BodyModelParams p;
  p.betas(i) = value;
  return p;
}

TEST(BuiltinMesh, MeshIsAClosedOutwardSurface) {
  // What the data claims (renderers then skip back faces), checked below.
  EXPECT_TRUE(Model().data().closed_mesh);
  const BodyModelData& d = Model().data();
  const int n = MeshCount();
  ASSERT_GT(d.faces.cols(), 0);
  EXPECT_LT(d.faces.maxCoeff(), n);  // no face uses a marker
  std::vector<int> used(n, 0);
  std::map<std::pair<int, int>, int> directed_edges;
  const Eigen::Matrix3Xd& v = d.vertex_template;
  double volume = 0.0;
  for (int f = 0; f < d.faces.cols(); ++f) {
    const Eigen::Vector3i t = d.faces.col(f);
    ASSERT_TRUE(t(0) != t(1) && t(1) != t(2) && t(0) != t(2)) << "face " << f;
    EXPECT_GT((v.col(t(1)) - v.col(t(0))).cross(v.col(t(2)) - v.col(t(0))).norm(), 1e-10) << "face " << f;
    for (int a = 0; a < 3; ++a) {
      ++used[t(a)];
      ++directed_edges[{t(a), t((a + 1) % 3)}];
    }
    volume += v.col(t(0)).dot(v.col(t(1)).cross(v.col(t(2)))) / 6.0;
  }
  for (int i = 0; i < n; ++i) EXPECT_GT(used[i], 0) << "vertex " << i << " unused";
  // Closed and consistently oriented: every directed edge once, its reverse once.
  for (const auto& [edge, count] : directed_edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed_edges.count({edge.second, edge.first}), 1u);
  }
  // Outward: positive enclosed volume, of a plausible body (~0.06-0.1 m^3 with overlaps).
  EXPECT_GT(volume, 0.05);
  EXPECT_LT(volume, 0.15);
}

/// Whether (a, b) lies in some mesh triangle projected onto the coordinate plane (ia, ib).
bool InsideProjection(const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xi& faces, int ia, int ib, const Vector3d& p) {
  for (int f = 0; f < faces.cols(); ++f) {
    Eigen::Vector2d c[3];
    for (int k = 0; k < 3; ++k) c[k] = Eigen::Vector2d(v(ia, faces(k, f)), v(ib, faces(k, f)));
    const Eigen::Vector2d q(p(ia), p(ib));
    const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
    const double d0 = cross(c[1] - c[0], q - c[0]), d1 = cross(c[2] - c[1], q - c[1]), d2 = cross(c[0] - c[2], q - c[2]);
    if ((d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0)) return true;
  }
  return false;
}

TEST(BuiltinMesh, MeshEnclosesTheSkeletonAndKeypoints) {
  for (const BodyModelParams& p : {BodyModelParams{}, WithBeta(5, -3.0), WithBeta(7, -3.0)}) {
    const PosedBody posed = Model().Pose(p);
    const Eigen::Matrix3Xd mesh = posed.vertices.leftCols(MeshCount());
    for (int j = 0; j < smplx::kJointCount; ++j) {
      const Vector3d joint = posed.joints.col(j);
      EXPECT_TRUE(InsideProjection(mesh, Model().data().faces, 0, 1, joint)) << smplx::JointName(j) << " front";
      EXPECT_TRUE(InsideProjection(mesh, Model().data().faces, 2, 1, joint)) << smplx::JointName(j) << " side";
    }
  }
  // Surface keypoints lie near the mesh (within 2.5 cm of some vertex).
  const Eigen::Matrix3Xd mesh = Mesh(BodyModelParams{});
  const Eigen::Matrix3Xd all = Model().Pose(BodyModelParams{}).vertices;
  for (int m = MeshCount(); m < Model().vertex_count(); ++m) {
    const double nearest = (mesh.colwise() - all.col(m)).colwise().norm().minCoeff();
    EXPECT_LT(nearest, 0.025) << "marker " << m - MeshCount();
  }
}

// Bending the big joints stretches no mesh edge by more than 3x: the skinning blends
// across the joints so bends do not tear.
TEST(BuiltinMesh, BendsDoNotTearTheMesh) {
  BodyModelParams p;
  p.pose.col(smplx::kLeftElbow) = Vector3d(0.0, -2.0, 0.0);
  p.pose.col(smplx::kRightShoulder) = Vector3d(0.0, 0.0, -1.2);
  p.pose.col(smplx::kLeftKnee) = Vector3d(1.8, 0.0, 0.0);
  p.pose.col(smplx::kRightHip) = Vector3d(-1.4, 0.0, 0.0);
  p.pose.col(smplx::kSpine2) = Vector3d(0.5, 0.3, 0.0);
  p.pose.col(smplx::kHead) = Vector3d(0.4, 0.6, 0.0);
  p.pose.col(smplx::kLeftIndex2) = Vector3d(0.0, 0.0, -1.4);
  p.pose.col(smplx::kRightFoot) = Vector3d(-0.6, 0.0, 0.0);
  const Eigen::Matrix3Xd rest = Mesh(BodyModelParams{}), bent = Mesh(p);
  const Eigen::Matrix3Xi& faces = Model().data().faces;
  double worst = 0.0;
  for (int f = 0; f < faces.cols(); ++f) {
    for (int a = 0; a < 3; ++a) {
      const int i = faces(a, f), j = faces((a + 1) % 3, f);
      worst = std::max(worst, (bent.col(i) - bent.col(j)).norm() / (rest.col(i) - rest.col(j)).norm());
    }
  }
  EXPECT_LT(worst, 3.0);
}

/// Orthographic depth test seen along -z of `view` (world to camera rotation): how far the
/// nearest mesh surface over `p` lies in front of p (m; negative: p is in front of all of
/// it; -inf: no surface over p).
double OccludingDepth(const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xi& faces, const Eigen::Matrix3d& view,
                      const Vector3d& p) {
  const Vector3d q = view * p;
  double nearest = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < faces.cols(); ++f) {
    const Vector3d a = view * v.col(faces(0, f)), b = view * v.col(faces(1, f)), c = view * v.col(faces(2, f));
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-14) continue;
    const double w0 = ((b - q).x() * (c - q).y() - (b - q).y() * (c - q).x()) / area;
    const double w1 = ((c - q).x() * (a - q).y() - (c - q).y() * (a - q).x()) / area;
    const double w2 = 1.0 - w0 - w1;
    if (w0 < 0 || w1 < 0 || w2 < 0) continue;
    nearest = std::max(nearest, w0 * a.z() + w1 * b.z() + w2 * c.z());
  }
  return nearest - q.z();
}

// Markers a camera in front of the person sees (nose, eyes, toes, the face landmarks on
// the front of the face) lie on or in front of the mesh; heels do, seen from behind.
TEST(BuiltinMesh, DoesNotHideVisibleKeypoints) {
  const PosedBody posed = Model().Pose(BodyModelParams{});
  const Eigen::Matrix3Xd mesh = posed.vertices.leftCols(MeshCount());
  const Eigen::Matrix3Xi& faces = Model().data().faces;
  const Eigen::Matrix3d front = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d back = Eigen::AngleAxisd(std::numbers::pi, Vector3d::UnitY()).toRotationMatrix();
  const auto marker = [&](int m) { return Vector3d(posed.vertices.col(MeshCount() + m)); };
  constexpr double kTolerance = 0.004;
  for (int side : {0, 1}) {
    EXPECT_LT(OccludingDepth(mesh, faces, front, marker(builtin::kEyeMarker + side)), kTolerance);
    EXPECT_LT(OccludingDepth(mesh, faces, front, marker(builtin::kBigToeMarker + side)), kTolerance);
    EXPECT_LT(OccludingDepth(mesh, faces, front, marker(builtin::kSmallToeMarker + side)), kTolerance);
    EXPECT_LT(OccludingDepth(mesh, faces, back, marker(builtin::kHeelMarker + side)), kTolerance);
    EXPECT_GT(OccludingDepth(mesh, faces, front, marker(builtin::kHeelMarker + side)), 0.1);  // behind the foot
  }
  for (int i = 0; i < 68; ++i) {
    if (i <= 2 || (i >= 14 && i <= 16)) continue;  // the contour near the ears lies on the silhouette
    EXPECT_LT(OccludingDepth(mesh, faces, front, marker(builtin::kFaceMarker + i)), kTolerance) << "landmark " << i;
  }
}

}  // namespace
}  // namespace tcap
