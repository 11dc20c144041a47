#pragma once
/// @file The feedback loop of one rig (Zhang et al., ICCV 2021, Section 6): the people of
/// frame t fitted (body stage, or the full fit when parts are given), their meshes rendered
/// into every view as occupancy maps, and the maps attached to frame t + 1's detections
/// before association. The same object serves offline replay and the fusion node.

#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "fusion/feedback/occupancy_map.h"
#include "fusion/fitting/total_fitter.h"

namespace tcap {

/// Fits, renders and attaches; not thread-safe.
class FeedbackLoop {
 public:
  /// `model` must outlive the loop.
  FeedbackLoop(const BodyModel& model, std::vector<Camera> cameras, FittingOptions fitting = {},
               OccupancyOptions occupancy = {});

  /// Fits `skeletons` (with `parts`, if any) and renders the occupancy of every view.
  /// Returns the fitted bodies.
  std::vector<FittedBody> Update(const std::vector<Skeleton3D>& skeletons, const std::vector<PartObservation>& parts = {});
  /// Sets the candidates' tau of `frame` (the next frame) from the last Update; no-op before the first.
  void Attach(FrameDetections* frame) const;

  /// The last Update's maps, one per camera (empty before the first).
  const std::vector<OccupancyMap>& maps() const { return maps_; }
  double fit_ms() const { return fit_ms_; }        ///< last Update: fitting
  double render_ms() const { return render_ms_; }  ///< last Update: posing, rendering, distance transforms

 private:
  const BodyModel& model_;
  std::vector<Camera> cameras_;
  TotalFitter fitter_;
  OccupancyOptions occupancy_;
  std::vector<OccupancyMap> maps_;
  double fit_ms_ = 0, render_ms_ = 0;
};

}  // namespace tcap
