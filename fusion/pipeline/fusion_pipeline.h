#pragma once
/// @file The fusion side of one frame, without transport: 4D association and tracking of
/// the frame's views (Zhang et al., CVPR 2020), the fitted extremities of earlier frames
/// refining the tracks, the two-stage SMPL-X fit with the frame's hand and face
/// observations (Zhang et al., ICCV 2021, Section 5), and the occupancy maps of the fitted
/// bodies that go back to the views as feedback (Section 6). The fusion node, `tcap replay`
/// and `tcap process` all run their frames through this one object, so what they compute
/// is the same; they differ only in where the views come from and where results go.

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "fusion/association/association_options.h"
#include "fusion/association/four_d_associator.h"
#include "common/occupancy/occupancy_map.h"
#include "fusion/fitting/fitting_options.h"
#include "fusion/fitting/total_fitter.h"
#include "fusion/output/smpl_writer.h"

namespace tcap {

/// Options of FusionPipeline.
struct FusionPipelineOptions {
  /// Joint layout of the views (FindLayout name). The fit needs BODY25.
  std::string layout = "BODY25";
  AssociationOptions association;
  /// Fit() is used: the fitter is built (TotalFitter with `fitting`).
  bool fit = false;
  FittingOptions fitting;
  /// With fit: Fit() also renders every view's occupancy map of the fitted bodies (the
  /// feedback masks).
  bool feedback = false;
  OccupancyOptions occupancy;  ///< of the feedback maps
  /// With feedback: the fitted wrists and head of each fit refine the tracks at the next
  /// Associate() (RefinedExtremities, carried to that frame by CarryRefinement). Off, the
  /// masks still go back but the tracks keep their triangulated extremities.
  bool refine_extremities = true;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// Body-only feedback for sequences without hands and faces (`tcap replay --feedback`,
/// the interaction bench): the body stage of the fit only, one thread, masks on, the tracks'
/// extremities left as triangulated (no fitted hands or face to improve them).
FusionPipelineOptions BodyFeedbackOptions(AssociationOptions association = {});

/// What Fit() made of one frame.
struct FittedFrame {
  int64_t frame = 0;
  std::vector<FittedBody> bodies;     ///< one per skeleton fitted, in the same order
  std::vector<FittedPerson> people;   ///< the same, posed, for WriteSmplFrame
  std::vector<OccupancyMap> maps;     ///< feedback: one per camera, rig order (else empty)
  int hand_views = 0, face_views = 0; ///< observations the fits used, summed over bodies
};

/// One rig's fusion pipeline. Associate() must be called by one thread, frames in
/// increasing order; Fit() by one thread (it may be another: the fusion node fits off its
/// network loop), frames in increasing order. The two share only the queued refinements.
class FusionPipeline {
 public:
  /// `model` must outlive the pipeline.
  /// @throws std::invalid_argument for invalid options or an empty rig.
  FusionPipeline(const BodyModel& model, std::vector<Camera> cameras, FusionPipelineOptions options);

  /// Associates and tracks the next frame's views (one per camera, rig order; occupancy
  /// priors already attached where feedback is on) and returns its people. Then the
  /// refinements queued by earlier fits are applied to the tracks (they shape the next
  /// frames); the number of joints they replaced is added to joints_refined().
  std::vector<Skeleton3D> Associate(const FrameDetections& views, AssociationStats* stats = nullptr);
  /// Fits frame `frame`'s people (the skeletons Associate returned for it) with its part
  /// observations; with feedback renders the maps and queues the refinements.
  /// @throws std::logic_error when built without fit; what the fitter throws.
  FittedFrame Fit(int64_t frame, const std::vector<Skeleton3D>& skeletons, const std::vector<PartObservation>& parts);

  const std::vector<Camera>& cameras() const { return cameras_; }
  const SkeletonLayout& layout() const { return layout_; }
  const FusionPipelineOptions& options() const { return options_; }
  const BodyModel& model() const { return model_; }
  /// Tracked joints replaced by fitted extremities so far.
  int64_t joints_refined() const { return joints_refined_; }

 private:
  /// A fitted person's extremities, waiting for the next Associate().
  struct PendingRefinement {
    Skeleton3D at_fit;
    Eigen::Matrix3Xd fitted;
    std::vector<bool> refine;
  };
  void ApplyRefinements(const std::vector<Skeleton3D>& latest);

  const BodyModel& model_;
  std::vector<Camera> cameras_;
  FusionPipelineOptions options_;
  const SkeletonLayout& layout_;
  FourDAssociator associator_;
  std::unique_ptr<TotalFitter> fitter_;
  std::mutex refine_mutex_;
  std::vector<PendingRefinement> pending_;
  int64_t joints_refined_ = 0;
};

/// Sets every view's occupancy priors from the maps of the previous fit (AttachOccupancy),
/// as an edge does with the masks it received; no-op for empty `maps`.
void AttachMaps(const std::vector<OccupancyMap>& maps, FrameDetections* views);

}  // namespace tcap
