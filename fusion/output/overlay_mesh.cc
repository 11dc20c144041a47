#include "fusion/output/overlay_mesh.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/render/label_renderer.h"

namespace tcap {
namespace {

// Two neighbouring pixels of one person whose depths differ by more than this lie on two
// surfaces (an arm in front of the chest): no normal is taken across them.
constexpr double kMaxDepthStep = 0.05;
// Light that does not depend on the normal, so surfaces seen edge-on stay visible.
constexpr double kAmbient = 0.35;
// A wire edge counts as seen when its midpoint is at most this far behind its own surface.
constexpr double kWireDepthTolerance = 0.03;

LabelImage RenderView(const Camera& camera, const std::vector<OverlayMesh>& meshes, const Eigen::Matrix3Xi& faces,
                      bool closed, double scale) {
  std::vector<RenderMesh> render;
  for (size_t i = 0; i < meshes.size(); ++i) render.push_back({static_cast<int>(i), &meshes[i].vertices, &faces, closed});
  RenderOptions options;
  options.scale = scale;
  return RenderLabels(camera, render, options);
}

/// Camera-frame points of the grid pixels of a label image, from their rendered depth
/// (pinhole back-projection: lens distortion does not matter for shading).
class DepthSurface {
 public:
  DepthSurface(const Camera& camera, const LabelImage& labels)
      : labels_(labels), K_inv_(camera.K().inverse()),
        step_x_(static_cast<double>(labels.full_width) / labels.width),
        step_y_(static_cast<double>(labels.full_height) / labels.height) {}

  Eigen::Vector3d Point(int x, int y) const {
    const Eigen::Vector3d pixel((x + 0.5) * step_x_ - 0.5, (y + 0.5) * step_y_ - 0.5, 1.0);
    return labels_.Depth(x, y) * (K_inv_ * pixel);
  }

  /// Lambert factor in [0, 1] of grid pixel (x, y), lit from the camera.
  double Lambert(int x, int y) const {
    const Eigen::Vector3d p = Point(x, y);
    const Eigen::Vector3d normal = Tangent(x, y, 1, 0, p).cross(Tangent(x, y, 0, 1, p));
    const double n = normal.norm() * p.norm();
    return n > 0 ? std::abs(normal.dot(p)) / n : 1.0;
  }

 private:
  bool Continues(int x, int y, int label, double depth) const {
    return labels_.Label(x, y) == label && std::abs(labels_.Depth(x, y) - depth) < kMaxDepthStep;
  }
  /// The surface's direction along (dx, dy) at (x, y): a central difference where both
  /// neighbours lie on the same surface, one-sided where one does, zero where none does.
  Eigen::Vector3d Tangent(int x, int y, int dx, int dy, const Eigen::Vector3d& p) const {
    const int label = labels_.Label(x, y);
    const double depth = labels_.Depth(x, y);
    const bool ahead = Continues(x + dx, y + dy, label, depth), behind = Continues(x - dx, y - dy, label, depth);
    const Eigen::Vector3d a = ahead ? Point(x + dx, y + dy) : p, b = behind ? Point(x - dx, y - dy) : p;
    return a - b;
  }

  const LabelImage& labels_;
  Eigen::Matrix3d K_inv_;
  double step_x_, step_y_;
};

/// Gives background pixels with at least three 4-neighbours of one person that person and
/// their mean depth. The built-in body's silhouette has see-through pinholes of a pixel
/// (8 in 130,000 covered pixels in a view of the Pose2Sim run, pixels no projected
/// triangle contains); drawn, each would be an outlined speck.
void FillPinholes(LabelImage* labels) {
  const LabelImage source = *labels;
  constexpr int kDx[] = {-1, 1, 0, 0}, kDy[] = {0, 0, -1, 1};
  for (int y = 0; y < source.height; ++y)
    for (int x = 0; x < source.width; ++x) {
      if (source.Label(x, y) >= 0) continue;
      // Three of four neighbours share a label only if the first or the second has it.
      for (int candidate : {source.Label(x - 1, y), source.Label(x + 1, y)}) {
        if (candidate < 0) continue;
        int count = 0;
        float depth = 0;
        for (int n = 0; n < 4; ++n)
          if (source.Label(x + kDx[n], y + kDy[n]) == candidate) ++count, depth += source.Depth(x + kDx[n], y + kDy[n]);
        if (count < 3) continue;
        const size_t i = static_cast<size_t>(y) * source.width + x;
        labels->labels[i] = static_cast<int16_t>(candidate);
        labels->depth[i] = depth / count;
        break;
      }
    }
}

bool OnOutline(const LabelImage& labels, int x, int y) {
  const int label = labels.Label(x, y);
  return labels.Label(x - 1, y) != label || labels.Label(x + 1, y) != label || labels.Label(x, y - 1) != label ||
         labels.Label(x, y + 1) != label;
}

void Shade(const Camera& camera, const LabelImage& labels, const std::vector<cv::Scalar>& colours, double opacity,
           cv::Mat* image) {
  const DepthSurface surface(camera, labels);
  const int width = std::min(labels.width, image->cols), height = std::min(labels.height, image->rows);
  for (int y = 0; y < height; ++y) {
    cv::Vec3b* row = image->ptr<cv::Vec3b>(y);
    for (int x = 0; x < width; ++x) {
      const int label = labels.Label(x, y);
      if (label < 0) continue;
      const bool outline = OnOutline(labels, x, y);
      const double light = outline ? 1.0 : kAmbient + (1.0 - kAmbient) * surface.Lambert(x, y);
      const double weight = outline ? 1.0 : opacity;
      for (int c = 0; c < 3; ++c)
        row[x][c] = cv::saturate_cast<uchar>((1.0 - weight) * row[x][c] + weight * light * colours[label][c]);
    }
  }
}

/// Every edge of `faces` once (vertex pairs, smaller index first).
std::vector<std::pair<int, int>> UniqueEdges(const Eigen::Matrix3Xi& faces) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * faces.cols());
  for (int f = 0; f < faces.cols(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = faces(k, f), b = faces((k + 1) % 3, f);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

void Wire(const Camera& camera, const LabelImage& labels, const std::vector<OverlayMesh>& meshes,
          const Eigen::Matrix3Xi& faces, const OverlayOptions& options, cv::Mat* image) {
  const std::vector<std::pair<int, int>> edges = UniqueEdges(faces);
  cv::Mat layer = image->clone();
  for (size_t m = 0; m < meshes.size(); ++m) {
    const Eigen::Matrix3Xd& v = meshes[m].vertices;
    const cv::Scalar colour = TrackColour(meshes[m].id);
    for (const auto& [a, b] : edges) {
      if (!PointVisible(labels, camera, 0.5 * (v.col(a) + v.col(b)), static_cast<int>(m), kWireDepthTolerance)) continue;
      Eigen::Vector2d pa, pb;
      if (!camera.Project(v.col(a), &pa) || !camera.Project(v.col(b), &pb)) continue;
      const cv::Point2d qa = OverlayPixel(pa, options.scale), qb = OverlayPixel(pb, options.scale);
      if (Drawable(qa, image->size()) && Drawable(qb, image->size())) cv::line(layer, qa, qb, colour, 1, cv::LINE_AA);
    }
  }
  cv::addWeighted(layer, options.mesh_opacity, *image, 1.0 - options.mesh_opacity, 0.0, *image);
}

}  // namespace

std::vector<OverlayMesh> PoseOverlayMeshes(const BodyModel& model, const std::vector<FittedPerson>& people) {
  std::vector<OverlayMesh> meshes;
  meshes.reserve(people.size());
  for (const FittedPerson& person : people) meshes.push_back({person.id, model.Pose(person.params, true).vertices});
  return meshes;
}

void DrawMeshes(const Camera& camera, const std::vector<OverlayMesh>& meshes, const Eigen::Matrix3Xi& faces,
                bool closed, const OverlayOptions& options, cv::Mat* image) {
  options.Validate();
  if (image == nullptr || image->type() != CV_8UC3)
    throw std::invalid_argument("DrawMeshes: the image must be 8-bit BGR");
  if (options.mesh == MeshStyle::kOff || meshes.empty()) return;
  LabelImage labels = RenderView(camera, meshes, faces, closed, options.scale);
  if (options.mesh == MeshStyle::kWire) return Wire(camera, labels, meshes, faces, options, image);
  std::vector<cv::Scalar> colours;
  for (const OverlayMesh& mesh : meshes) colours.push_back(TrackColour(mesh.id));
  FillPinholes(&labels);
  Shade(camera, labels, colours, options.mesh_opacity, image);
}

}  // namespace tcap
