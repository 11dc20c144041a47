#pragma once
/// @file The synthetic world as a rig for the nodes: every node builds the same world from
/// the same arguments, so edges and fusion agree on cameras and frames without files.

#include <cstdint>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Command-line description of a synthetic rig (`--synthetic-*` flags of the nodes).
struct SyntheticRigArgs {
  int cameras = 0;        ///< 0: not a synthetic rig
  int people = 4;
  uint64_t seed = 1;
  int frames = 250;
  double fps = 25.0;
  bool enabled() const { return cameras > 0; }
};

/// The synthetic rig's cameras (names "0", "1", ...).
/// @throws std::invalid_argument for invalid arguments, naming the field.
std::vector<Camera> SyntheticRigCameras(const SyntheticRigArgs& args);

/// Every frame's detections of one camera of the synthetic rig.
/// @throws std::invalid_argument for invalid arguments or a camera outside the rig.
std::vector<ViewDetections> SyntheticCameraFrames(const SyntheticRigArgs& args, int camera);

}  // namespace tcap
