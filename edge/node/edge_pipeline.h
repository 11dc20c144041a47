#pragma once
/// @file One camera's side of a frame, without transport: the body detections of frame t
/// (DetectionSource) and, once the skeletons it needs are known, the hand and face
/// observations bootstrapped from them (PartMode, edge_parts.h). The edge node runs it
/// between DDS samples; `tcap process` runs one per camera in one process. Both therefore
/// detect and bootstrap alike.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "edge/bootstrap/bootstrap_options.h"
#include "edge/bootstrap/part_bootstrapper.h"
#include "edge/camera/detection_source.h"
#include "edge/node/edge_parts.h"
#include "edge/node/part_source.h"

namespace tcap {

/// Options of EdgePipeline.
struct EdgePipelineOptions {
  int camera_index = 0;  ///< the camera's index in the rig (PartObservation::view)
  /// Hand and face bootstrapping (see PartMode); anything but kOff needs a PartSource.
  PartMode parts = PartMode::kOff;
  /// Reach of the local association of skeleton joints to this view's detections (px).
  double association_max_pixels = 25.0;
  BootstrapOptions bootstrap;
  /// The model whose hands place the regressions (PartBootstrapper); null: BuiltinBodyModel().
  /// Must outlive the pipeline.
  const BodyModel* hand_model = nullptr;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// One camera's per-frame pipeline. Frames go in increasing order; not thread-safe.
class EdgePipeline {
 public:
  /// @throws std::invalid_argument on invalid options, a null detection source, or a part
  /// mode without a part source.
  EdgePipeline(EdgePipelineOptions options, Camera camera, std::unique_ptr<DetectionSource> detections,
               std::unique_ptr<PartSource> parts);

  /// The body detections of frame `frame`, kept for its part stage; nothing when the
  /// source had no usable data for it (counted in skips()).
  std::optional<ViewDetections> Detect(int frame);
  /// Fusion's skeletons of frame `frame` (the part stage associates them with this view).
  void AddSkeletons(int64_t frame, std::vector<Skeleton3D> people);
  /// Whether AddSkeletons was called for `frame` (and it is still kept).
  bool HasSkeletons(int64_t frame) const { return skeletons_.count(frame) > 0; }
  /// The part stage of frame `frame` (after its Detect): the people of the skeletons it
  /// needs (the same frame's, or the previous two predicted forward: PartMode) bootstrapped
  /// in this view. Nothing when those skeletons or detections are missing. Older history
  /// than the stage needs is dropped.
  /// @throws std::logic_error in PartMode::kOff.
  std::optional<std::vector<PartObservation>> Bootstrap(int frame);

  const Camera& camera() const { return camera_; }
  const EdgePipelineOptions& options() const { return options_; }
  bool bootstrapping() const { return options_.parts != PartMode::kOff; }
  /// The detections' layout and the source's frame count (nothing for a live camera).
  const SkeletonLayout& layout() const { return detections_->layout(); }
  std::optional<int> FrameCount() const { return detections_->FrameCount(); }
  DetectionSkips skips() const { return detections_->skips(); }

 private:
  EdgePipelineOptions options_;
  Camera camera_;
  std::unique_ptr<DetectionSource> detections_;
  std::unique_ptr<PartSource> parts_;
  std::optional<PartBootstrapper> bootstrapper_;
  SkeletonHistory skeletons_;
  DetectionHistory detected_;
};

}  // namespace tcap
