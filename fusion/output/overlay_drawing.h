#pragma once
/// @file Overlays of a capture run's results on camera frames: projected 3D skeletons
/// coloured by track id (the id written by the head), each view's hand keypoints with their
/// finger chains and 68 face landmarks, optionally the 2D body candidates, and the fitted
/// meshes (overlay_mesh.h). Pure drawing on cv::Mat (OpenCV imgproc): reading and writing
/// videos stays with the caller (`tcap render`).
///
/// Image pixels: the overlay image is the camera's image resized by OverlayOptions::scale,
/// so camera pixel p (pixel centres at integers, as Camera) is drawn at
/// scale * (p + 0.5) - 0.5. The caller resizes the frame accordingly.

#include <opencv2/core.hpp>
#include <vector>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "fusion/output/overlay_mesh.h"
#include "fusion/output/overlay_style.h"

namespace tcap {

/// What is drawn on the views of one frame.
struct FrameOverlay {
  /// Layout of `people`'s joints: limbs are joint-to-parent bones; nullptr draws the
  /// joints without limbs.
  const SkeletonLayout* layout = nullptr;
  std::vector<Skeleton3D> people;  ///< world joints (m); confidence 0 = not estimated
  /// Entry v: the hands and faces view v's edge reported (PartObservation pixels); may be
  /// shorter than the rig (views without parts).
  std::vector<std::vector<PartObservation>> parts;
  std::vector<OverlayMesh> meshes;  ///< posed fitted bodies (PoseOverlayMeshes)
  /// The faces of `meshes` (BodyModelData::faces); may be null when `meshes` is empty.
  const Eigen::Matrix3Xi* mesh_faces = nullptr;
  bool mesh_closed = false;  ///< BodyModelData::closed_mesh of that model
  /// Entry v: view v's 2D body candidates (drawn with OverlayOptions::draw_detections).
  FrameDetections detections;
};

/// Draws skeleton `person` projected into `camera`: bones to the parent joint (both ends
/// estimated and in front of the camera) and joint dots in TrackColour(person.id), the id
/// above the topmost joint.
void DrawSkeleton(const Camera& camera, const Skeleton3D& person, const SkeletonLayout* layout,
                  const OverlayOptions& options, cv::Mat* image);

/// Draws one hand (21 keypoints: wrist, then thumb to pinky, 4 each, joined wrist to tip)
/// or face (68 iBUG landmarks joined along jaw, brows, nose, eyes and lips) in a lighter
/// tint of its person's colour; keypoints of confidence 0 break the chains.
/// @throws std::invalid_argument when the keypoint count does not match the part.
void DrawPart(const PartObservation& part, const OverlayOptions& options, cv::Mat* image);

/// Draws every candidate of `detections` with a positive score as a small grey dot.
void DrawDetections(const ViewDetections& detections, const OverlayOptions& options, cv::Mat* image);

/// Draws `frame` on view `view` (the camera's index in the rig) in the order mesh,
/// detections, skeletons, parts, so that lines stay above the surface.
/// @throws std::invalid_argument for invalid options, a null image or one that is not
/// 8-bit BGR, or meshes without faces.
void DrawFrameOverlay(const Camera& camera, int view, const FrameOverlay& frame, const OverlayOptions& options,
                      cv::Mat* image);

}  // namespace tcap
