#include "common/render/label_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tcap {
namespace {

using ::testing::HasSubstr;

// A 200 x 100 camera at the world origin looking along +z (world = camera frame: x right,
// y down), f = 100 px, principal point at the image centre.
constexpr int kWidth = 200, kHeight = 100;
constexpr double kF = 100.0, kCx = 99.5, kCy = 49.5;

Camera TestCamera(int width = kWidth, int height = kHeight, std::vector<double> distortion = {}) {
  Eigen::Matrix3d K;
  K << kF, 0, kCx, 0, kF, kCy, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> cam_from_world;
  cam_from_world << Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero();
  return Camera("test", K, cam_from_world, width, height, std::move(distortion));
}

/// A mesh that owns its arrays, with a RenderMesh view of them.
struct Mesh {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi faces;
  RenderMesh View(int label) const { return RenderMesh{label, &vertices, &faces}; }
};

/// Axis-aligned rectangle [x0, x1] x [y0, y1] at depth z, as two triangles.
Mesh Square(double x0, double x1, double y0, double y1, double z) {
  Mesh m;
  m.vertices.resize(3, 4);
  m.vertices << x0, x1, x1, x0, y0, y0, y1, y1, z, z, z, z;
  m.faces.resize(3, 2);
  m.faces << 0, 0, 1, 2, 2, 3;
  return m;
}

RenderOptions Scale(double scale) {
  RenderOptions o;
  o.scale = scale;
  return o;
}

int CountLabel(const LabelImage& image, int label) {
  int n = 0;
  for (int16_t l : image.labels) n += l == label;
  return n;
}

// Exact pixel coverage: at z = 2 the square spans u in [74.5, 124.5] and v in [37, 62]; the
// pixel centres inside are u = 75..124 and, by the top-left rule (top edge included, bottom
// edge excluded), v = 37..61. The shared diagonal leaves no gap.
TEST(LabelRenderer, SquareFacingTheCameraCoversTheExpectedPixelsAndDepth) {
  const Camera camera = TestCamera();
  const Mesh square = Square(-0.5, 0.5, -0.25, 0.25, 2.0);
  const LabelImage image = RenderLabels(camera, {square.View(7)}, Scale(1.0));
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const bool inside = x >= 75 && x <= 124 && y >= 37 && y <= 61;
      ASSERT_EQ(image.Label(x, y), inside ? 7 : -1) << "pixel " << x << ", " << y;
      if (inside) {
        ASSERT_FLOAT_EQ(image.Depth(x, y), 2.0f);
      } else {
        ASSERT_TRUE(std::isinf(image.Depth(x, y)));
      }
    }
  }
  EXPECT_EQ(CountLabel(image, 7), 50 * 25);
  EXPECT_EQ(image.Label(-1, 0), -1);
  EXPECT_TRUE(std::isinf(image.Depth(kWidth, 0)));
}

TEST(LabelRenderer, BothWindingsAreDrawn) {
  const Camera camera = TestCamera();
  Mesh square = Square(-0.5, 0.5, -0.25, 0.25, 2.0);
  const LabelImage front = RenderLabels(camera, {square.View(1)}, Scale(1.0));
  square.faces.row(1).swap(square.faces.row(2));
  const LabelImage back = RenderLabels(camera, {square.View(1)}, Scale(1.0));
  EXPECT_EQ(front.labels, back.labels);
  EXPECT_EQ(CountLabel(back, 1), 50 * 25);
}

TEST(LabelRenderer, NearerSquareWinsWhereTheyOverlapRegardlessOfDrawOrder) {
  const Camera camera = TestCamera();
  const Mesh far = Square(-0.9, 0.3, -0.45, 0.45, 3.0);  // u 69.5..109.5, v 34.5..64.5
  const Mesh near = Square(-0.3, 0.9, -0.2, 0.2, 2.0);   // u 84.5..144.5, v 39.5..59.5
  const LabelImage a = RenderLabels(camera, {far.View(0), near.View(1)}, Scale(1.0));
  const LabelImage b = RenderLabels(camera, {near.View(1), far.View(0)}, Scale(1.0));
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.depth, b.depth);
  // Overlap (u 85..109 at v 50): the nearer square.
  EXPECT_EQ(a.Label(100, 50), 1);
  EXPECT_FLOAT_EQ(a.Depth(100, 50), 2.0f);
  // Only the far square (left of the near one, or above it).
  EXPECT_EQ(a.Label(75, 50), 0);
  EXPECT_FLOAT_EQ(a.Depth(75, 50), 3.0f);
  EXPECT_EQ(a.Label(100, 37), 0);
  // Only the near square.
  EXPECT_EQ(a.Label(130, 50), 1);
  EXPECT_EQ(a.Label(190, 50), -1);
}

TEST(LabelRenderer, EqualDepthsGoToTheSmallerLabelInAnyOrder) {
  const Camera camera = TestCamera();
  const Mesh s = Square(-0.5, 0.5, -0.25, 0.25, 2.0);
  const LabelImage a = RenderLabels(camera, {s.View(3), s.View(2)}, Scale(1.0));
  const LabelImage b = RenderLabels(camera, {s.View(2), s.View(3)}, Scale(1.0));
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(CountLabel(a, 2), 50 * 25);
}

// Depth must be the ray-plane intersection (perspective-correct 1/z interpolation), not a
// linear interpolation of z in the image.
TEST(LabelRenderer, DepthIsPerspectiveCorrectOnASlantedSquare) {
  const Camera camera = TestCamera();
  Mesh slanted;
  slanted.vertices.resize(3, 4);
  // Plane z = 2 + 2 x: depth 1 at x = -0.5, 3 at x = 0.5.
  slanted.vertices << -0.5, 0.5, 0.5, -0.5, -0.3, -0.3, 0.3, 0.3, 1.0, 3.0, 3.0, 1.0;
  slanted.faces.resize(3, 2);
  slanted.faces << 0, 0, 1, 2, 2, 3;
  const LabelImage image = RenderLabels(camera, {slanted.View(0)}, Scale(1.0));
  int checked = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (image.Label(x, y) != 0) continue;
      // Ray (a, b, 1) meets z = 2 + 2 x at z = 2 / (1 - 2 a).
      const double a = (x - kCx) / kF;
      const double expected = 2.0 / (1.0 - 2.0 * a);
      ASSERT_NEAR(image.Depth(x, y), expected, 1e-5 * expected) << "pixel " << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

// A plane tiled by a jittered grid of triangles: shared edges must leave no uncovered pixel
// centre (watertightness of the fill rule).
TEST(LabelRenderer, SharedEdgesLeaveNoCracks) {
  const Camera camera = TestCamera();
  constexpr int n = 12;
  Mesh grid;
  grid.vertices.resize(3, (n + 1) * (n + 1));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  for (int r = 0; r <= n; ++r) {
    for (int c = 0; c <= n; ++c) {
      const bool border = r == 0 || c == 0 || r == n || c == n;
      const double x = -0.6 + 1.2 * c / n + (border ? 0.0 : jitter(rng));
      const double y = -0.3 + 0.6 * r / n + (border ? 0.0 : jitter(rng));
      grid.vertices.col(r * (n + 1) + c) << x, y, 2.0;
    }
  }
  grid.faces.resize(3, 2 * n * n);
  for (int r = 0, f = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const int v = r * (n + 1) + c;
      grid.faces.col(f++) << v, v + 1, v + n + 2;
      grid.faces.col(f++) << v, v + n + 2, v + n + 1;
    }
  }
  const LabelImage image = RenderLabels(camera, {grid.View(4)}, Scale(1.0));
  // The outer boundary spans u in [69.5, 129.5], v in [34.5, 64.5]: pixels 70..129 x 35..64.
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const bool inside = x >= 70 && x <= 129 && y >= 35 && y <= 64;
      ASSERT_EQ(image.Label(x, y), inside ? 4 : -1) << "pixel " << x << ", " << y;
    }
  }
}

/// Ray-cast reference: for every grid pixel centre, the nearest triangle hit at z >= near
/// (ties to the smaller label). Undistorted TestCamera only.
struct Reference {
  std::vector<int> labels;
  std::vector<double> depth;
};

Reference RayCast(const std::vector<std::pair<int, const Mesh*>>& meshes, int width, int height, double near) {
  Reference ref{std::vector<int>(width * height, -1),
                std::vector<double>(width * height, std::numeric_limits<double>::infinity())};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double u = (x + 0.5) * kWidth / width - 0.5, v = (y + 0.5) * kHeight / height - 0.5;
      const Eigen::Vector3d dir((u - kCx) / kF, (v - kCy) / kF, 1.0);
      for (const auto& [label, mesh] : meshes) {
        for (int f = 0; f < mesh->faces.cols(); ++f) {
          const Eigen::Vector3d a = mesh->vertices.col(mesh->faces(0, f));
          const Eigen::Vector3d e1 = mesh->vertices.col(mesh->faces(1, f)) - a;
          const Eigen::Vector3d e2 = mesh->vertices.col(mesh->faces(2, f)) - a;
          Eigen::Matrix3d M;
          M << -dir, e1, e2;
          if (std::abs(M.determinant()) < 1e-12) continue;
          const Eigen::Vector3d s = M.inverse() * (-a);  // t dir = a + b1 e1 + b2 e2
          if (s(1) < 0 || s(2) < 0 || s(1) + s(2) > 1) continue;
          const double z = s(0);  // dir.z = 1, so t is the camera depth
          if (z < near) continue;
          const int i = y * width + x;
          if (z < ref.depth[i] || (z == ref.depth[i] && label < ref.labels[i])) {
            ref.depth[i] = z;
            ref.labels[i] = label;
          }
        }
      }
    }
  }
  return ref;
}

/// Pixels where the renderer and the reference disagree on the label or (by more than float
/// precision) on the depth. Only pixel centres exactly on an edge or vertex may legitimately
/// differ: the reference counts them as covered, the top-left rule gives them to at most one
/// of the triangles meeting there, possibly a farther one of the same label.
int Mismatches(const LabelImage& image, const Reference& ref) {
  int bad = 0;
  for (size_t i = 0; i < image.labels.size(); ++i) {
    const bool same_depth =
        ref.labels[i] < 0 || std::abs(image.depth[i] - ref.depth[i]) <= 1e-5 * ref.depth[i];
    bad += image.labels[i] != ref.labels[i] || !same_depth;
  }
  return bad;
}

TEST(LabelRenderer, TrianglePartlyBehindTheCameraRendersOnlyItsVisiblePart) {
  const Camera camera = TestCamera();
  Mesh tri;
  tri.vertices.resize(3, 3);
  // Two vertices in front, one 1 m behind the camera: naive projection would wrap around.
  tri.vertices << -0.4, 0.4, 0.1, 0.2, 0.2, -0.5, 2.0, 2.0, -1.0;
  tri.faces.resize(3, 1);
  tri.faces << 0, 1, 2;
  RenderOptions options = Scale(1.0);
  options.near = 0.05;
  const LabelImage image = RenderLabels(camera, {tri.View(2)}, options);
  const Reference ref = RayCast({{2, &tri}}, image.width, image.height, options.near);
  EXPECT_GT(CountLabel(image, 2), 1000);
  EXPECT_LE(Mismatches(image, ref), 3);  // pixel centres within 1/256 px of an edge may differ
  for (float d : image.depth) EXPECT_TRUE(std::isinf(d) || d >= options.near * 0.999);

  // Entirely behind the near plane: nothing.
  tri.vertices.row(2).setConstant(0.04);
  EXPECT_EQ(CountLabel(RenderLabels(camera, {tri.View(2)}, options), 2), 0);
  tri.vertices.row(2).setConstant(-3.0);
  EXPECT_EQ(CountLabel(RenderLabels(camera, {tri.View(2)}, options), 2), 0);
}

// Random triangles with random per-vertex depths, built in the image: vertices project
// onto a 1/64 pixel lattice, which the renderer's 1/256 grid-pixel snapping represents
// exactly at scales 1 and 1/4, so any difference from the ray caster is a real error (or a
// pixel centre exactly on an edge).
TEST(LabelRenderer, RandomSceneMatchesARayCaster) {
  const Camera camera = TestCamera();
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> u_lattice(-20 * 64, (kWidth + 20) * 64), v_lattice(-20 * 64, (kHeight + 20) * 64);
  std::uniform_int_distribution<int> offset(-25 * 64, 25 * 64);
  std::uniform_real_distribution<double> depth(0.5, 4.0), depth_offset(-0.4, 0.4);
  std::vector<Mesh> meshes(3);
  for (Mesh& m : meshes) {
    constexpr int kTriangles = 25;
    m.vertices.resize(3, 3 * kTriangles);
    m.faces.resize(3, kTriangles);
    for (int f = 0; f < kTriangles; ++f) {
      const int u0 = u_lattice(rng), v0 = v_lattice(rng);
      const double z0 = depth(rng);
      for (int k = 0; k < 3; ++k) {
        const double u = (k == 0 ? u0 : u0 + offset(rng)) / 64.0, v = (k == 0 ? v0 : v0 + offset(rng)) / 64.0;
        const double z = z0 + depth_offset(rng);
        m.vertices.col(3 * f + k) << z * (u - kCx) / kF, z * (v - kCy) / kF, z;
      }
      m.faces.col(f) << 3 * f, 3 * f + 1, 3 * f + 2;
    }
  }
  for (double scale : {1.0, 0.25}) {
    const LabelImage image =
        RenderLabels(camera, {meshes[0].View(0), meshes[1].View(1), meshes[2].View(2)}, Scale(scale));
    const Reference ref =
        RayCast({{0, &meshes[0]}, {1, &meshes[1]}, {2, &meshes[2]}}, image.width, image.height, 0.05);
    const size_t covered = image.labels.size() - CountLabel(image, -1);
    EXPECT_GT(covered, image.labels.size() / 5) << "scene too sparse";
    EXPECT_LE(Mismatches(image, ref), 4) << "scale " << scale;
  }
}

// Grid pixel = floor((u + 0.5) * 0.5): the square's u in [74.5, 124.5] maps to [37, 62]
// (columns 37..61) and v in [37, 62] to [18.25, 30.75] (rows 19..30).
TEST(LabelRenderer, ScaleSetsTheResolution) {
  const Camera camera = TestCamera();
  const Mesh square = Square(-0.5, 0.5, -0.25, 0.25, 2.0);
  const LabelImage half = RenderLabels(camera, {square.View(0)}, Scale(0.5));
  EXPECT_EQ(half.width, 100);
  EXPECT_EQ(half.height, 50);
  EXPECT_EQ(half.full_width, kWidth);
  EXPECT_EQ(half.scale, 0.5);
  EXPECT_EQ(CountLabel(half, 0), 25 * 12);
  EXPECT_EQ(half.Label(37, 19), 0);
  EXPECT_EQ(half.Label(61, 30), 0);
  EXPECT_EQ(half.Label(36, 19), -1);
  EXPECT_EQ(half.Label(37, 31), -1);
  // Full-resolution lookups.
  EXPECT_EQ(half.LabelAtImagePixel({100.0, 50.0}), 0);
  EXPECT_FLOAT_EQ(half.DepthAtImagePixel({100.0, 50.0}), 2.0f);
  EXPECT_EQ(half.LabelAtImagePixel({10.0, 10.0}), -1);
  EXPECT_EQ(half.LabelAtImagePixel({-1.0, 50.0}), -1);
  EXPECT_TRUE(std::isinf(half.DepthAtImagePixel({100.0, 100.0})));
  int x = -5, y = -5;
  EXPECT_TRUE(half.ToGrid({199.4, 99.4}, &x, &y));
  EXPECT_EQ(x, 99);
  EXPECT_EQ(y, 49);
  EXPECT_FALSE(half.ToGrid({199.6, 0.0}, &x, &y));

  // Sizes round to the nearest integer: 201 x 101 at 0.25 is 50 x 25.
  const LabelImage quarter = RenderLabels(TestCamera(201, 101), {square.View(0)}, Scale(0.25));
  EXPECT_EQ(quarter.width, 50);
  EXPECT_EQ(quarter.height, 25);
  EXPECT_GT(CountLabel(quarter, 0), 60);
  EXPECT_LT(CountLabel(quarter, 0), 100);
}

// With distortion the triangle lands where Camera::Project puts its vertices.
TEST(LabelRenderer, VerticesAreProjectedWithLensDistortion) {
  const Camera camera = TestCamera(kWidth, kHeight, {-0.3, 0.1, 0.0, 0.0, 0.0});
  const Eigen::Vector3d centre(0.7, 0.35, 1.0);  // far off-axis: distortion moves it by pixels
  Mesh tri;
  tri.vertices.resize(3, 3);
  tri.vertices.col(0) = centre + Eigen::Vector3d(-0.02, -0.02, 0);
  tri.vertices.col(1) = centre + Eigen::Vector3d(0.02, -0.02, 0);
  tri.vertices.col(2) = centre + Eigen::Vector3d(0.0, 0.03, 0);
  tri.faces.resize(3, 1);
  tri.faces << 0, 1, 2;
  const LabelImage image = RenderLabels(camera, {tri.View(5)}, Scale(1.0));
  Eigen::Vector2d distorted;
  ASSERT_TRUE(camera.Project(centre, &distorted));
  const Eigen::Vector2d pinhole(kCx + kF * centre.x() / centre.z(), kCy + kF * centre.y() / centre.z());
  ASSERT_GT((distorted - pinhole).norm(), 8.0) << "the test needs a visible distortion";
  EXPECT_EQ(image.LabelAtImagePixel(distorted), 5);
  EXPECT_EQ(image.LabelAtImagePixel(pinhole), -1);
}

TEST(LabelRenderer, InvalidInputsAreRejectedWithTheirName) {
  const Camera camera = TestCamera();
  const Mesh square = Square(-0.5, 0.5, -0.25, 0.25, 2.0);
  auto message = [&](const std::vector<RenderMesh>& meshes, const RenderOptions& options) {
    try {
      RenderLabels(camera, meshes, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message({square.View(0)}, Scale(0.0)), HasSubstr("scale"));
  EXPECT_THAT(message({square.View(0)}, Scale(std::nan(""))), HasSubstr("scale"));
  RenderOptions bad_near;
  bad_near.near = 0.001;
  EXPECT_THAT(message({square.View(0)}, bad_near), HasSubstr("near"));
  EXPECT_THAT(message({square.View(0), square.View(40000)}, Scale(1.0)), HasSubstr("mesh 1: label 40000"));
  EXPECT_THAT(message({square.View(-2)}, Scale(1.0)), HasSubstr("label -2"));
  EXPECT_THAT(message({RenderMesh{0, &square.vertices, nullptr}}, Scale(1.0)), HasSubstr("null"));
  Mesh broken = square;
  broken.faces(2, 1) = 4;
  EXPECT_THAT(message({broken.View(0)}, Scale(1.0)), HasSubstr("4 vertices"));
}

TEST(LabelRenderer, NonFiniteVerticesDropOnlyTheirTriangles) {
  const Camera camera = TestCamera();
  Mesh square = Square(-0.5, 0.5, -0.25, 0.25, 2.0);
  square.vertices(0, 3) = std::numeric_limits<double>::quiet_NaN();  // vertex 3 is only in face 1
  const LabelImage image = RenderLabels(camera, {square.View(0)}, Scale(1.0));
  EXPECT_EQ(image.Label(120, 40), 0);   // face 0 (upper right half)
  EXPECT_EQ(image.Label(80, 58), -1);   // face 1 (lower left half) was dropped
}

/// An axis-aligned box, 12 triangles wound counter-clockwise seen from outside.
Mesh Box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  Mesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    m.vertices.col(i) = centre + Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                                 (i & 4) ? half.z() : -half.z());
  }
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  m.faces.resize(3, 12);
  for (int q = 0; q < 6; ++q) {
    for (int t = 0; t < 2; ++t) {
      Eigen::Vector3i f(quads[q][0], quads[q][1 + t], quads[q][2 + t]);
      const Eigen::Vector3d a = m.vertices.col(f(0)), b = m.vertices.col(f(1)), c = m.vertices.col(f(2));
      if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - centre) < 0) std::swap(f(1), f(2));  // outward
      m.faces.col(2 * q + t) = f;
    }
  }
  return m;
}

TEST(LabelRenderer, ClosedMeshesSkipBackFacesWithoutChangingTheResult) {
  const Camera camera = TestCamera();
  const Mesh box = Box({0.1, -0.05, 3.0}, {0.4, 0.3, 0.5});
  const Mesh other = Box({-0.3, 0.1, 4.0}, {0.5, 0.5, 0.3});
  RenderMesh closed_box = box.View(0), closed_other = other.View(1);
  closed_box.closed = closed_other.closed = true;
  const LabelImage all_faces = RenderLabels(camera, {box.View(0), other.View(1)}, Scale(1.0));
  const LabelImage culled = RenderLabels(camera, {closed_box, closed_other}, Scale(1.0));
  EXPECT_EQ(CountLabel(all_faces, 0), 32 * 24);  // the front face, 0.8 x 0.6 m at 2.5 m
  EXPECT_GT(CountLabel(all_faces, 1), 300);
  EXPECT_EQ(culled.labels, all_faces.labels);
  EXPECT_EQ(culled.depth, all_faces.depth);

  // The flag trusts the winding: an inward-wound box marked closed shows only its far side.
  Mesh inward = box;
  inward.faces.row(1).swap(inward.faces.row(2));
  RenderMesh closed_inward = inward.View(0);
  closed_inward.closed = true;
  const LabelImage wrong = RenderLabels(camera, {closed_inward}, Scale(1.0));
  EXPECT_EQ(wrong.LabelAtImagePixel({kCx, kCy}), 0);
  EXPECT_FLOAT_EQ(wrong.DepthAtImagePixel({kCx, kCy}), 3.5f);

  // With the camera inside a closed box (vertices behind the near plane) every face is drawn.
  const Mesh around = Box({0.0, 0.0, 0.0}, {2.0, 2.0, 2.0});
  RenderMesh closed_around = around.View(2);
  closed_around.closed = true;
  const LabelImage inside = RenderLabels(camera, {closed_around}, Scale(1.0));
  EXPECT_EQ(CountLabel(inside, 2), kWidth * kHeight);
  EXPECT_FLOAT_EQ(inside.DepthAtImagePixel({kCx, kCy}), 2.0f);
}

class PointVisibleTest : public ::testing::Test {
 protected:
  // Label 0: far square at z = 3 (x -0.9..0.3); label 1: near square at z = 2 (x -0.3..0.9).
  Camera camera_ = TestCamera();
  Mesh far_ = Square(-0.9, 0.3, -0.45, 0.45, 3.0);
  Mesh near_ = Square(-0.3, 0.9, -0.2, 0.2, 2.0);
  LabelImage image_ = RenderLabels(camera_, {far_.View(0), near_.View(1)}, RenderOptions());
};

TEST_F(PointVisibleTest, AnotherPersonInFrontOccludes) {
  // x = 0 lies in the overlap; at z = 3.05 the ray first meets the near square at z = 2.
  EXPECT_FALSE(PointVisible(image_, camera_, {0.0, 0.0, 3.05}, 0, 0.1));
  // The near person's own point just behind its surface is visible.
  EXPECT_TRUE(PointVisible(image_, camera_, {0.0, 0.0, 2.05}, 1, 0.1));
  // A point of person 0 in front of person 1's surface is visible.
  EXPECT_TRUE(PointVisible(image_, camera_, {0.0, 0.0, 1.5}, 0, 0.1));
}

TEST_F(PointVisibleTest, OwnSurfaceOccludesOnlyBeyondTheTolerance) {
  // x = -0.6: only the far square (z = 3) is there.
  EXPECT_TRUE(PointVisible(image_, camera_, {-0.6 * 3.05 / 3.0, 0.0, 3.05}, 0, 0.1));
  EXPECT_FALSE(PointVisible(image_, camera_, {-0.6 * 3.05 / 3.0, 0.0, 3.05}, 0, 0.01));
  EXPECT_FALSE(PointVisible(image_, camera_, {-0.6 * 3.3 / 3.0, 0.0, 3.3}, 0, 0.1));
  // Label -1: every surface counts as someone else's.
  EXPECT_FALSE(PointVisible(image_, camera_, {-0.6 * 3.05 / 3.0, 0.0, 3.05}, -1, 0.1));
  EXPECT_TRUE(PointVisible(image_, camera_, {-0.6 * 2.9 / 3.0, 0.0, 2.9}, -1, 0.1));
}

TEST_F(PointVisibleTest, BackgroundOutsideAndBehindTheCamera) {
  EXPECT_TRUE(PointVisible(image_, camera_, {0.0, 0.45 * 3.0, 3.0}, 0, 0.0));  // below both squares
  EXPECT_FALSE(PointVisible(image_, camera_, {5.0, 0.0, 2.0}, 0, 0.1));      // outside the image
  EXPECT_FALSE(PointVisible(image_, camera_, {0.0, 0.0, -2.0}, 0, 0.1));     // behind the camera
}

TEST_F(PointVisibleTest, RejectsAMismatchedImageOrTolerance) {
  EXPECT_THROW(PointVisible(image_, TestCamera(400, 200), {0, 0, 2}, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(PointVisible(image_, camera_, {0, 0, 2}, 0, -0.1), std::invalid_argument);
  EXPECT_THROW(PointVisible(image_, camera_, {0, 0, 2}, 0, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
