#pragma once
/// @file What the 3D web viewer (viewer_server.h, web/viewer.js) is sent, as JSON text
/// over its WebSocket. Two messages:
///  - the scene, once per connection: {"type": "scene", "cameras": [{"name", "center":
///    [x, y, z], "corners": 4 x [x, y, z]}], "faces": F x [a, b, c] (the body mesh's
///    triangles, shared by every person), "first_frame": F, "frames": N (a finished run:
///    frames F..F+N-1 may be asked for; N = 0 live), "fps": the run's frame rate (0 unknown)};
///  - a frame: {"type": "frame", "frame": f, "people": [{"id", "keypoints": K x [x, y, z, c],
///    "vertices": V x [x, y, z] (empty without a fitted body)}], "nodes": [{"name",
///    "latency_ms", "fps"}]}.
/// Keypoints are BODY_25 (25), then when present both hands (21 each, left first, OpenPose
/// order) and the face (70 or 68 landmarks); c = 0 marks a point not estimated. World frame,
/// metres, rounded to 0.1 mm (the viewer needs no more, and frames stay small).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "fusion/output/smpl_writer.h"

namespace tcap::viewer {

/// A camera as the viewer draws it: its centre and the corners of its image plane at a
/// depth along the optical axis (a frustum).
struct ViewerCamera {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 4> corners;  ///< image corners (0,0), (w,0), (w,h), (0,h) (world, m)
};

/// One person in one frame.
struct ViewerPerson {
  int id = 0;
  Eigen::Matrix4Xd keypoints;  ///< 4 x K: x, y, z, confidence (see the file comment)
  Eigen::Matrix3Xd vertices;   ///< 3 x V posed mesh vertices (world, m); empty without a fit
};

/// A node's figures in the viewer's side panel.
struct ViewerNode {
  std::string name;
  double latency_ms = 0;  ///< capture to output (ms); < 0 unknown
  double fps = 0;         ///< frames per second; < 0 unknown
};

/// The frustum of `camera`: the image corners back-projected (lens distortion ignored: the
/// drawing is schematic) to `depth` metres in front of it.
/// @throws std::invalid_argument for depth <= 0.
ViewerCamera CameraFrustum(const Camera& camera, double depth = 0.5);

/// The people of a frame: every skeleton, joined by track id with the fit of the same id
/// (whose mesh is posed with `model`, only its face-bearing vertices kept); a fit without a
/// skeleton keeps its model keypoints. A fit's keypoints replace the skeleton's when they
/// hold more points (hands and face).
std::vector<ViewerPerson> ViewerPeople(const std::vector<Skeleton3D>& skeletons,
                                       const std::vector<FittedPerson>& fits, const BodyModel& model);

/// The scene message. `faces` index the vertices of every ViewerPerson::vertices.
std::string SceneJson(const std::vector<ViewerCamera>& cameras, const Eigen::Matrix3Xi& faces, int first_frame,
                      int frame_count, double fps);

/// A frame message.
std::string FrameJson(int frame, const std::vector<ViewerPerson>& people, const std::vector<ViewerNode>& nodes);

}  // namespace tcap::viewer
