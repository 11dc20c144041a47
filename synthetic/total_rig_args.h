#pragma once
/// @file The synthetic total-capture world (synthetic/total_world.h) as a source for
/// the nodes: its cameras (fusion and edges agree on them from the same arguments), one
/// camera's body detections, and a PartSource over that camera's view parts for the edge's
/// hand and face bootstrapping, with the synthetic part backends.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "synthetic/total_world.h"
#include "synthetic/synthetic_part_backends.h"
#include "edge/node/part_source.h"

namespace tcap {

/// Command-line description of a synthetic total world (`--synthetic-total` and friends).
struct SyntheticTotalArgs {
  std::string scenario;  ///< a TotalScenarioNames() name; empty: not a total world
  uint64_t seed = 1;
  int frames = 100;
  int cameras = 0;       ///< 0: the scenario's own camera count
  double fps = 25.0;
  bool enabled() const { return !scenario.empty(); }
};

/// The world options for `args` (built-in model, default rig with the camera override).
/// @throws std::invalid_argument for invalid arguments, naming the field.
TotalWorldOptions TotalWorldOptionsFor(const SyntheticTotalArgs& args);

/// The world's cameras (names "0", "1", ...).
/// @throws std::invalid_argument for invalid arguments or an unknown scenario.
std::vector<Camera> SyntheticTotalCameras(const SyntheticTotalArgs& args);

/// One camera's view of a synthetic total world: every frame's detections and view parts,
/// generated once at construction, and the synthetic part backends over them
/// (SyntheticPartBackends, seeded with the world's seed).
class SyntheticTotalSource : public PartSource {
 public:
  /// @throws std::invalid_argument for invalid arguments, an unknown scenario or a camera outside the rig.
  SyntheticTotalSource(const SyntheticTotalArgs& args, int camera);

  const std::vector<Camera>& cameras() const { return world_->cameras(); }
  /// The camera's body detections of every frame.
  const std::vector<ViewDetections>& detections() const { return detections_; }
  /// Sets the backends' scene to frame `frame` of this camera; nothing outside the world.
  std::optional<PartBackends> Prepare(int frame, ViewFrame* view) override;

 private:
  int camera_;
  std::unique_ptr<TotalWorld> world_;  // the view parts point into it (regression biases)
  std::vector<ViewDetections> detections_;
  std::vector<std::vector<PartInView>> view_parts_;  // [frame]
  std::unique_ptr<SyntheticPartBackends> backends_;
};

}  // namespace tcap
