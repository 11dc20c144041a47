#pragma once
/// @file A camera edge's networks over its frames, as tcap-edge, `tcap process` and the
/// cluster name them: MoveNet for bodies, and for the part stage the palm detector, the
/// hand landmark network and dlib's face landmarks (one place that builds them, so that
/// every command runs the same backends with the same settings).

#include <memory>
#include <ostream>
#include <string>

#include "common/geometry/camera.h"
#include "edge/camera/camera_detection_source.h"
#include "edge/camera/camera_part_source.h"
#include "edge/capture/frame_source.h"

namespace tcap {

/// The networks' settings (tcap-edge's flags; a cluster's `detectors:` block).
struct CameraNetworks {
  std::string models = "build/models";  ///< the folder tcap models import wrote
  std::string body_model = "256";       ///< MoveNet input: "256" or "384x640"
  std::string body_layout = "BODY25";   ///< COCO17 or BODY25 (the part stage and the fit need BODY25)
  std::string hand_model = "full";      ///< hand landmark network: full or lite
  bool palm_detector = true;
  std::string palm_model = "handdetect-128";
  bool track = true;                    ///< hands and faces tracked from frame to frame
  int search_interval = 2;              ///< frames between searches of an empty RoI
  /// @throws std::invalid_argument naming the flag and the values it takes.
  void Validate() const;
};

/// A camera's detection source and, when asked, its part source (which looks at the
/// detection source's frames: keep both alive together).
struct CameraEdgeSources {
  std::unique_ptr<CameraDetectionSource> detections;
  std::unique_ptr<CameraPartSource> parts;
};

/// Opens the networks over `frames` for `camera` (rig index `index`); `with_parts` adds
/// the part stage's backends. Size rules and skipped frames are said on `log`.
/// @throws std::invalid_argument for invalid settings; std::runtime_error for a missing
/// model folder or model (naming it and the fix) or frames that do not fit the calibration.
CameraEdgeSources OpenCameraEdge(const Camera& camera, int index, std::unique_ptr<FrameSource> frames,
                                 const CameraNetworks& networks, bool with_parts, std::ostream& log);

}  // namespace tcap
