#pragma once
/// @file The fitted bodies drawn over a camera frame (OverlayOptions::mesh): a z-buffered
/// wireframe or a semi-transparent shaded silhouette, both from the project's CPU label
/// renderer (common/render/label_renderer.h) at the overlay's resolution, so a person hides
/// the far side of their own body and whoever stands behind them.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "fusion/output/overlay_style.h"
#include "fusion/output/smpl_writer.h"

namespace tcap {

/// One fitted person's posed surface.
struct OverlayMesh {
  int id = -1;                 ///< track id (TrackColour)
  Eigen::Matrix3Xd vertices;   ///< 3 x V posed vertices (world, m)
};

/// Poses every person of a frame with `model` (its mesh; BodyModel::Pose).
std::vector<OverlayMesh> PoseOverlayMeshes(const BodyModel& model, const std::vector<FittedPerson>& people);

/// Draws `meshes` (all sharing `faces`, a closed outward-wound mesh when `closed`, see
/// RenderMesh::closed) into `image`, an overlay of `camera` at options.scale, in the style
/// options.mesh, each in TrackColour(id):
///  - kShade: every covered pixel gets the person's colour, lit from the camera (Lambert
///    on normals taken from the rendered depth), blended over the frame with
///    options.mesh_opacity; the silhouette's edge is drawn opaque.
///  - kWire: every triangle edge whose midpoint the camera sees (PointVisible, 3 cm
///    tolerance) is drawn 1 pixel wide, blended with options.mesh_opacity.
///  - kOff: nothing.
/// Pixels beyond the rendered grid (a frame a few pixels larger than the calibration) and
/// grid pixels beyond the image (a cropped frame) are left alone.
/// @throws std::invalid_argument for invalid options, a null or non-BGR image, or a face
/// index outside a mesh's vertices.
void DrawMeshes(const Camera& camera, const std::vector<OverlayMesh>& meshes, const Eigen::Matrix3Xi& faces,
                bool closed, const OverlayOptions& options, cv::Mat* image);

}  // namespace tcap
