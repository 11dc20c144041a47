#pragma once
/// @file Visibility masks for feedback (Zhang et al., ICCV 2021, Section 6): every fitted
/// person's mesh rendered into one view with a z-buffer at reduced resolution gives a
/// per-person label map; a distance transform turns each person's mask into a continuous
/// occupancy tau in [0, 1] (1 inside, falling linearly to 0 at `falloff_px` outside), so
/// motion between frames is tolerated. The edge (or offline replay) reads tau at each body
/// keypoint candidate of the next frame (AttachOccupancy); association weighs its tracking
/// edges with it (Eq. 6).

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"
#include "common/render/label_renderer.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// How masks are rendered and softened.
struct OccupancyOptions {
  /// Mask resolution as a fraction of the image's. 1/8 keeps a limb several mask pixels wide
  /// on a 1 MP camera, and rendering 8 views x 4 people in under 5 ms (tcap bench feedback).
  double scale = 0.125;
  double falloff_px = 24.0;  ///< full-resolution pixels outside a mask at which tau reaches 0
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// One person's mesh to render (world vertices, triangles; borrowed for the call).
struct OccupantMesh {
  int person_id = -1;
  const Eigen::Matrix3Xd* vertices = nullptr;
  const Eigen::Matrix3Xi* faces = nullptr;
  bool closed = false;  ///< RenderMesh::closed: back faces may be skipped (BodyModelData::closed_mesh)
};

/// The occupancy of one view: the label map and, per person, the distance (mask pixels)
/// to that person's visible mask. Distances are kept only in a box around the mask grown by
/// the fall-off (tau is 0 beyond it), which makes the transforms a few per cent of the
/// view's pixels instead of all of them.
class OccupancyMap {
 public:
  OccupancyMap() = default;
  /// Renders `people` into `camera` and computes their distance fields.
  /// @throws std::invalid_argument for invalid options or meshes.
  static OccupancyMap Render(const Camera& camera, const std::vector<OccupantMesh>& people,
                             const OccupancyOptions& options);
  /// Rebuilds the distance fields from a label map (what an edge does with a received mask).
  /// labels: person index + 1 per pixel, 0 = background.
  static OccupancyMap FromLabels(int width, int height, int full_width, int full_height,
                                 std::vector<int> person_ids, std::vector<uint8_t> labels, double falloff_px);

  const std::vector<int>& person_ids() const { return person_ids_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Label per mask pixel: index into person_ids() + 1, 0 = background (row-major).
  const std::vector<uint8_t>& labels() const { return labels_; }
  double falloff_px() const { return falloff_px_; }
  /// tau of person_ids()[index] at a full-resolution pixel (0 outside the image).
  double Tau(int index, const Eigen::Vector2d& pixel) const;
  /// tau of person_ids()[index] at every mask pixel (row-major), for dumps.
  std::vector<float> TauImage(int index) const;

 private:
  /// Distances (mask pixels) to one person's mask inside `box` (mask pixel coordinates,
  /// row-major values); empty box: the person is not visible in this view.
  struct DistanceField {
    int x0 = 0, y0 = 0, width = 0, height = 0;
    std::vector<float> values;
  };
  void ComputeDistances();
  /// Distance (mask pixels) of mask pixel (x, y) to person `index`'s mask, +inf beyond its box.
  float Distance(int index, int x, int y) const;

  int width_ = 0, height_ = 0, full_width_ = 0, full_height_ = 0;
  double falloff_px_ = 24.0;
  std::vector<int> person_ids_;
  std::vector<uint8_t> labels_;
  std::vector<DistanceField> distance_;  // per person
};

/// Sets every candidate's tau (and the view's tau_person_ids) from `map`.
void AttachOccupancy(const OccupancyMap& map, ViewDetections* detections);

}  // namespace tcap
