#include "common/render/label_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace tcap {
namespace {

// Vertex positions are snapped to 1/256 grid pixel so that edge functions are exact
// integers (watertight shared edges, an exact fill rule).
constexpr int kSubpixelBits = 8;
constexpr int64_t kOne = int64_t{1} << kSubpixelBits;
// Vertices further than this (grid pixels) from the origin drop their triangles: with
// |coordinate| < 2^28 fixed-point units every edge function stays below 2^60.
constexpr double kGuardPixels = double(int64_t{1} << 20);

/// A projected vertex: grid position (grid pixels, exact and snapped to fixed point) and
/// inverse camera depth (1/m). Coverage uses the snapped position (exact edge functions),
/// depth the exact one (snapping would shift depth on steep triangles by up to 1/512 px of
/// their depth gradient).
struct ScreenVertex {
  int64_t x = 0, y = 0;
  double gx = 0.0, gy = 0.0;
  double inv_z = 0.0;
};

enum VertexState : uint8_t { kInFront, kBehindNear, kUnusable };

/// Maps a full-resolution (distorted) pixel to the fixed-point grid position. Returns false
/// for positions that are not finite or beyond the guard band.
bool ToFixed(const Eigen::Vector2d& pixel, double sx, double sy, ScreenVertex* out) {
  const double gx = (pixel.x() + 0.5) * sx - 0.5;
  const double gy = (pixel.y() + 0.5) * sy - 0.5;
  if (!(std::abs(gx) < kGuardPixels && std::abs(gy) < kGuardPixels)) return false;  // also rejects NaN
  out->gx = gx;
  out->gy = gy;
  // Round half away from zero without a libm call (|value| < 2^28, exact in double).
  const double fx = gx * kOne, fy = gy * kOne;
  out->x = static_cast<int64_t>(fx + (fx >= 0 ? 0.5 : -0.5));
  out->y = static_cast<int64_t>(fy + (fy >= 0 ? 0.5 : -0.5));
  return true;
}

/// Edge function of the directed edge a -> b at p (twice the signed area of a, b, p). For a
/// triangle v0, v1, v2 with EdgeFunction(v0, v1, v2) > 0 ("positive orientation": clockwise
/// on screen, image y pointing down) it is positive on the interior side of every edge.
int64_t EdgeFunction(const ScreenVertex& a, const ScreenVertex& b, int64_t px, int64_t py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

/// Top-left rule for a positively oriented triangle with image y pointing down: an edge
/// is "left" when it runs upwards (interior to its right) and "top" when it is horizontal
/// and runs to the right (interior below it). Pixel centres exactly on such an edge belong
/// to the triangle; on the other edges they belong to the neighbour.
/// Written with bitwise operators so that it compiles without branches (their direction is
/// random from triangle to triangle).
int64_t TopLeftBias(const ScreenVertex& a, const ScreenVertex& b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return static_cast<int64_t>((dy < 0) | ((dy == 0) & (dx > 0))) - 1;  // 0 on top-left edges, else -1
}

/// Branch-free minimum and maximum of three (compiled to conditional moves).
int64_t Min3(int64_t a, int64_t b, int64_t c) {
  const int64_t m = a < b ? a : b;
  return m < c ? m : c;
}
int64_t Max3(int64_t a, int64_t b, int64_t c) {
  const int64_t m = a > b ? a : b;
  return m > c ? m : c;
}

/// The z-buffer: per grid pixel the inverse depth 1/z as float (0 = empty) and the label.
class Rasterizer {
 public:
  Rasterizer(int width, int height, float* inv_depth, int16_t* labels)
      : width_(width), height_(height), inv_depth_(inv_depth), labels_(labels) {}

  /// Draws one triangle with `label`: either winding, or with `skip_back_faces` only those
  /// counter-clockwise seen from the camera (negative area with image y down).
  void Draw(const ScreenVertex* v0, const ScreenVertex* v1, const ScreenVertex* v2, int16_t label,
            bool skip_back_faces) {
    // Pixel centres inside the bounding box first: most body triangles at reduced
    // resolution are a pixel or two, and many cover no centre at all.
    const int64_t min_x = Min3(v0->x, v1->x, v2->x), max_x = Max3(v0->x, v1->x, v2->x);
    const int64_t min_y = Min3(v0->y, v1->y, v2->y), max_y = Max3(v0->y, v1->y, v2->y);
    // Arithmetic shifts floor; ceil(a / 2^k) = -floor(-a / 2^k).
    const int x0 = static_cast<int>(std::max<int64_t>(0, -((-min_x) >> kSubpixelBits)));
    const int x1 = static_cast<int>(std::min<int64_t>(width_ - 1, max_x >> kSubpixelBits));
    if (x0 > x1) return;
    const int y0 = static_cast<int>(std::max<int64_t>(0, -((-min_y) >> kSubpixelBits)));
    const int y1 = static_cast<int>(std::min<int64_t>(height_ - 1, max_y >> kSubpixelBits));
    if (y0 > y1) return;
    const int64_t area = EdgeFunction(*v0, *v1, v2->x, v2->y);
    if (area == 0) return;  // degenerate after snapping: covers no pixel centre
    if (area > 0 && skip_back_faces) return;
    if (area < 0) std::swap(v1, v2);  // to positive orientation

    // Edge i is the one opposite vertex i, biased by -1 (one fixed-point unit squared)
    // unless it is a top-left edge.
    const ScreenVertex* v[3] = {v0, v1, v2};
    int64_t row[3], step_x[3], step_y[3];
    const int64_t px = int64_t{x0} << kSubpixelBits, py = int64_t{y0} << kSubpixelBits;
    constexpr int kFrom[3] = {1, 2, 0}, kTo[3] = {2, 0, 1};
    for (int i = 0; i < 3; ++i) {
      const ScreenVertex& a = *v[kFrom[i]];
      const ScreenVertex& b = *v[kTo[i]];
      step_x[i] = -(b.y - a.y) * kOne;
      step_y[i] = (b.x - a.x) * kOne;
      row[i] = EdgeFunction(a, b, px, py) + TopLeftBias(a, b);
    }
    // The plane of 1/z over the (unsnapped) grid positions: 1/z = w0 + dx (x - x0) + dy (y - y0).
    double inv_z_dx = 0.0, inv_z_dy = 0.0;
    const double ux = v1->gx - v0->gx, uy = v1->gy - v0->gy, wx = v2->gx - v0->gx, wy = v2->gy - v0->gy;
    const double det = ux * wy - wx * uy;
    if (std::abs(det) > 1e-12) {
      const double inv_det = 1.0 / det;
      const double du = v1->inv_z - v0->inv_z, dw = v2->inv_z - v0->inv_z;
      inv_z_dx = (du * wy - dw * uy) * inv_det;
      inv_z_dy = (dw * ux - du * wx) * inv_det;
    }
    double inv_z_row = v0->inv_z + inv_z_dx * (x0 - v0->gx) + inv_z_dy * (y0 - v0->gy);
    // Covered centres may lie up to 1/512 px outside the unsnapped triangle; clamping to the
    // vertices' range keeps such extrapolations (on nearly edge-on triangles) from leaving
    // it, in particular from turning negative, which the integer depth test would misorder.
    const float inv_z_lo = static_cast<float>(std::min(v0->inv_z, std::min(v1->inv_z, v2->inv_z)));
    const float inv_z_hi = static_cast<float>(std::max(v0->inv_z, std::max(v1->inv_z, v2->inv_z)));

    // Walk the box along its longer side in the inner loop: body triangles at reduced
    // resolution are often one or two pixels wide and several tall, and the per-line
    // overhead (setup, a mispredicted loop exit) would dominate short inner loops.
    const ptrdiff_t start = static_cast<ptrdiff_t>(y0) * width_ + x0;
    if (x1 - x0 >= y1 - y0) {
      Scan(start, x1 - x0 + 1, y1 - y0 + 1, 1, width_, row, step_x, step_y, inv_z_row, inv_z_dx, inv_z_dy, inv_z_lo,
           inv_z_hi, label);
    } else {
      Scan(start, y1 - y0 + 1, x1 - x0 + 1, width_, 1, row, step_y, step_x, inv_z_row, inv_z_dy, inv_z_dx, inv_z_lo,
           inv_z_hi, label);
    }
  }

 private:
  /// The z-test over `outer` lines of `inner` pixels from buffer index `start`; `row` holds
  /// the biased edge functions at the first pixel, `in`/`out` their steps along and across
  /// the lines, and the inverse depth starts at `w` with steps `w_in`/`w_out`.
  void Scan(ptrdiff_t start, int inner, int outer, ptrdiff_t in_stride, ptrdiff_t out_stride, const int64_t* row,
            const int64_t* in, const int64_t* out, double w, double w_in, double w_out, float w_lo, float w_hi,
            int16_t label) {
    const int64_t in0 = in[0], in1 = in[1], in2 = in[2];
    const int64_t out0 = out[0], out1 = out[1], out2 = out[2];
    int64_t r0 = row[0], r1 = row[1], r2 = row[2];
    const uint32_t label_bits = static_cast<uint16_t>(label);
    for (int o = 0; o < outer; ++o, start += out_stride, r0 += out0, r1 += out1, r2 += out2, w += w_out) {
      int64_t e0 = r0, e1 = r1, e2 = r2;
      double inv_z = w;
      float* depth = inv_depth_ + start;
      int16_t* labels = labels_ + start;
      for (int i = 0; i < inner; ++i, depth += in_stride, labels += in_stride, e0 += in0, e1 += in1, e2 += in2,
               inv_z += w_in) {
        // Branch-free: for triangles of a few pixels whether a centre is covered, or nearer,
        // is a coin toss, and mispredicted branches cost more than the whole test. Positive
        // floats order like their bit patterns, so the depth test is on integers. `covered`
        // is 1 when the three (biased) edge functions are all >= 0 (their OR's sign is clear).
        const uint32_t covered = static_cast<uint32_t>(~(e0 | e1 | e2) >> 63) & 1u;
        const float new_inv_z = std::min(std::max(static_cast<float>(inv_z), w_lo), w_hi);
        uint32_t new_bits, old_bits;
        std::memcpy(&new_bits, &new_inv_z, sizeof new_bits);
        std::memcpy(&old_bits, depth, sizeof old_bits);
        const uint32_t old_label = static_cast<uint16_t>(*labels);
        const uint32_t take = covered & (static_cast<uint32_t>(new_bits > old_bits) |
                                         (static_cast<uint32_t>(new_bits == old_bits) &
                                          static_cast<uint32_t>(label < static_cast<int16_t>(old_label))));
        const uint32_t mask = 0u - take;
        const uint32_t bits = (new_bits & mask) | (old_bits & ~mask);
        std::memcpy(depth, &bits, sizeof bits);
        *labels = static_cast<int16_t>((label_bits & mask) | (old_label & ~mask));
      }
    }
  }

  int width_, height_;
  float* inv_depth_;
  int16_t* labels_;
};

void CheckMesh(const RenderMesh& mesh, size_t index) {
  const std::string name = "RenderLabels: mesh " + std::to_string(index);
  if (mesh.vertices == nullptr || mesh.faces == nullptr) throw std::invalid_argument(name + ": null vertices or faces");
  if (mesh.label < 0 || mesh.label > std::numeric_limits<int16_t>::max()) {
    throw std::invalid_argument(name + ": label " + std::to_string(mesh.label) + " is outside 0..32767");
  }
  if (mesh.faces->cols() > 0) {
    const int lo = mesh.faces->minCoeff(), hi = mesh.faces->maxCoeff();
    if (lo < 0 || hi >= mesh.vertices->cols()) {
      throw std::invalid_argument(name + ": face indices span " + std::to_string(lo) + ".." + std::to_string(hi) +
                                  " but the mesh has " + std::to_string(mesh.vertices->cols()) + " vertices");
    }
  }
}

/// Sizes `image` for `camera` at `scale` and clears it: no label, empty depth.
void ClearImage(const Camera& camera, double scale, LabelImage* out) {
  LabelImage& image = *out;
  image.full_width = camera.width();
  image.full_height = camera.height();
  image.scale = scale;
  image.width = std::max(1, static_cast<int>(std::lround(camera.width() * scale)));
  image.height = std::max(1, static_cast<int>(std::lround(camera.height() * scale)));
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  image.labels.assign(pixels, -1);   // keeps the capacity of a reused image
  image.depth.assign(pixels, 0.0f);  // inverse depth while drawing
}

/// How world points reach the grid: the camera, its depth (z = depth_row X + depth_offset),
/// the near plane and the full-resolution pixel to grid scale.
struct GridProjection {
  const Camera& camera;
  Eigen::RowVector3d depth_row;
  double depth_offset;
  double near;
  double sx, sy;
};

/// Per vertex of the mesh being drawn: grid position, state and camera depth.
struct VertexScratch {
  std::vector<ScreenVertex> screen;
  std::vector<uint8_t> state;
  std::vector<double> camera_z;
};

/// Projects every vertex of `V` into `*scratch`; whether any lies behind the near plane.
bool ProjectVertices(const GridProjection& grid, const Eigen::Matrix3Xd& V, VertexScratch* scratch) {
  std::vector<ScreenVertex>& screen = scratch->screen;
  std::vector<uint8_t>& state = scratch->state;
  std::vector<double>& camera_z = scratch->camera_z;
  const Eigen::Index n = V.cols();
  bool any_behind = false;
  screen.resize(n);
  state.resize(n);
  camera_z.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d X = V.col(i);
    const double z = grid.depth_row.dot(X) + grid.depth_offset;
    camera_z[i] = z;
    if (!std::isfinite(z) || !X.allFinite()) {
      state[i] = kUnusable;
    } else if (z < grid.near) {
      state[i] = kBehindNear;
      any_behind = true;
    } else {
      Eigen::Vector2d pixel;
      const bool ok = grid.camera.Project(X, &pixel) && ToFixed(pixel, grid.sx, grid.sy, &screen[i]);
      screen[i].inv_z = 1.0 / z;
      state[i] = ok ? kInFront : kUnusable;
    }
  }
  return any_behind;
}

/// Draws the part of triangle a, b, c (vertices of `V`, some behind the near plane) in front
/// of it: clipped against z = near (Sutherland-Hodgman, one plane), 3 or 4 vertices remain.
/// Intersections are interpolated in the world frame, where camera z is affine.
void DrawClipped(const GridProjection& grid, const Eigen::Matrix3Xd& V, const VertexScratch& scratch, int a, int b,
                 int c, int16_t label, Rasterizer* raster) {
  const std::vector<uint8_t>& state = scratch.state;
  const std::vector<double>& camera_z = scratch.camera_z;
  const int corner[3] = {a, b, c};
  ScreenVertex polygon[4];
  int count = 0;
  bool usable = true;
  for (int k = 0; k < 3 && usable; ++k) {
    const int i = corner[k], j = corner[(k + 1) % 3];
    const bool i_in = state[i] == kInFront, j_in = state[j] == kInFront;
    if (i_in) polygon[count++] = scratch.screen[i];
    if (i_in != j_in) {
      const double s = (grid.near - camera_z[i]) / (camera_z[j] - camera_z[i]);
      const Eigen::Vector3d X = V.col(i) + s * (V.col(j) - V.col(i));
      Eigen::Vector2d pixel;
      ScreenVertex& out = polygon[count++];
      usable = grid.camera.Project(X, &pixel) && ToFixed(pixel, grid.sx, grid.sy, &out);
      out.inv_z = 1.0 / grid.near;
    }
  }
  if (!usable) return;
  raster->Draw(&polygon[0], &polygon[1], &polygon[2], label, false);
  if (count == 4) raster->Draw(&polygon[0], &polygon[2], &polygon[3], label, false);
}

/// Draws every triangle of `mesh`: those in front of the near plane whole, those it cuts
/// clipped, none with an unusable vertex.
void DrawMesh(const GridProjection& grid, const RenderMesh& mesh, VertexScratch* scratch, Rasterizer* raster) {
  const Eigen::Matrix3Xd& V = *mesh.vertices;
  const Eigen::Matrix3Xi& F = *mesh.faces;
  const auto label = static_cast<int16_t>(mesh.label);
  const bool any_behind = ProjectVertices(grid, V, scratch);
  std::vector<ScreenVertex>& screen = scratch->screen;
  const std::vector<uint8_t>& state = scratch->state;

  // A closed mesh entirely in front of the camera shows only front faces; cut by the near
  // plane its inside can show, so every face is drawn then.
  const bool cull = mesh.closed && !any_behind;
  for (Eigen::Index f = 0; f < F.cols(); ++f) {
    const int a = F(0, f), b = F(1, f), c = F(2, f);
    const int all = state[a] | state[b] | state[c];
    if (all == kInFront) {
      raster->Draw(&screen[a], &screen[b], &screen[c], label, cull);
      continue;
    }
    if (state[a] == kUnusable || state[b] == kUnusable || state[c] == kUnusable) continue;
    if (state[a] == kBehindNear && state[b] == kBehindNear && state[c] == kBehindNear) continue;
    DrawClipped(grid, V, *scratch, a, b, c, label, raster);
  }
}

}  // namespace

void RenderOptions::Validate() const {
  if (!(std::isfinite(scale) && scale > 0.0 && scale <= 4.0)) {
    throw std::invalid_argument("RenderOptions.scale = " + std::to_string(scale) + ": must be in (0, 4]");
  }
  if (!(std::isfinite(near) && near >= 0.002)) {
    throw std::invalid_argument("RenderOptions.near = " + std::to_string(near) +
                                " m: must be finite and at least 0.002 m (Camera::Project's limit is 1 mm)");
  }
}

int LabelImage::Label(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return -1;
  return labels[static_cast<size_t>(y) * width + x];
}

float LabelImage::Depth(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return std::numeric_limits<float>::infinity();
  return depth[static_cast<size_t>(y) * width + x];
}

bool LabelImage::ToGrid(const Eigen::Vector2d& image_pixel, int* x, int* y) const {
  if (full_width <= 0 || full_height <= 0) return false;
  const double gx = (image_pixel.x() + 0.5) * width / full_width;
  const double gy = (image_pixel.y() + 0.5) * height / full_height;
  if (!(gx >= 0.0 && gy >= 0.0 && gx < width && gy < height)) return false;  // also rejects NaN
  *x = std::min(width - 1, static_cast<int>(gx));
  *y = std::min(height - 1, static_cast<int>(gy));
  return true;
}

int LabelImage::LabelAtImagePixel(const Eigen::Vector2d& image_pixel) const {
  int x, y;
  return ToGrid(image_pixel, &x, &y) ? Label(x, y) : -1;
}

float LabelImage::DepthAtImagePixel(const Eigen::Vector2d& image_pixel) const {
  int x, y;
  return ToGrid(image_pixel, &x, &y) ? Depth(x, y) : std::numeric_limits<float>::infinity();
}

void RenderLabels(const Camera& camera, const std::vector<RenderMesh>& meshes, const RenderOptions& options,
                  LabelImage* out) {
  options.Validate();
  for (size_t m = 0; m < meshes.size(); ++m) CheckMesh(meshes[m], m);
  if (out == nullptr) throw std::invalid_argument("RenderLabels: null output image");

  LabelImage& image = *out;
  ClearImage(camera, options.scale, &image);
  const double sx = static_cast<double>(image.width) / camera.width();
  const double sy = static_cast<double>(image.height) / camera.height();
  const GridProjection grid{camera, camera.R().row(2), camera.t().z(), options.near, sx, sy};
  Rasterizer raster(image.width, image.height, image.depth.data(), image.labels.data());
  // Per-thread scratch, kept between calls: fresh buffers of a few hundred kB per call
  // would cost page faults comparable to the whole render.
  thread_local VertexScratch scratch;
  for (const RenderMesh& mesh : meshes) DrawMesh(grid, mesh, &scratch, &raster);

  // 1 / 0 = +inf marks the background (IEEE), so this loop needs no branch and vectorises.
  for (float& d : image.depth) d = 1.0f / d;
}

LabelImage RenderLabels(const Camera& camera, const std::vector<RenderMesh>& meshes, const RenderOptions& options) {
  LabelImage image;
  RenderLabels(camera, meshes, options, &image);
  return image;
}

bool PointVisible(const LabelImage& image, const Camera& camera, const Eigen::Vector3d& world_point, int label,
                  double depth_tolerance_m) {
  if (image.full_width != camera.width() || image.full_height != camera.height()) {
    throw std::invalid_argument("PointVisible: the label image was rendered for a " + std::to_string(image.full_width) +
                                "x" + std::to_string(image.full_height) + " image, camera '" + camera.name() + "' is " +
                                std::to_string(camera.width()) + "x" + std::to_string(camera.height()));
  }
  if (!(std::isfinite(depth_tolerance_m) && depth_tolerance_m >= 0.0)) {
    throw std::invalid_argument("PointVisible: depth_tolerance_m = " + std::to_string(depth_tolerance_m) +
                                ": must be finite and non-negative");
  }
  Eigen::Vector2d pixel;
  if (!camera.Project(world_point, &pixel) || !camera.InImage(pixel)) return false;
  int x, y;
  if (!image.ToGrid(pixel, &x, &y)) return false;
  const int surface_label = image.Label(x, y);
  if (surface_label < 0) return true;
  const double surface_depth = image.Depth(x, y);
  const double point_depth = camera.Depth(world_point);
  if (surface_label == label) return surface_depth >= point_depth - depth_tolerance_m;
  return surface_depth >= point_depth;
}

}  // namespace tcap
