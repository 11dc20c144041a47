#include "fusion/pipeline/fusion_pipeline.h"

#include <stdexcept>

#include "fusion/feedback/extremity_refinement.h"
#include "fusion/feedback/render_occupancy.h"

namespace tcap {
namespace {

const SkeletonLayout& LayoutNamed(const std::string& name) {
  const SkeletonLayout* layout = FindLayout(name);
  if (!layout) throw std::invalid_argument("FusionPipelineOptions: layout '" + name + "' is not BODY25, COCO17 or SHELF15");
  return *layout;
}

}  // namespace

void FusionPipelineOptions::Validate() const {
  const SkeletonLayout& known = LayoutNamed(layout);
  if (fit && &known != &Body25Layout())
    throw std::invalid_argument("FusionPipelineOptions: fit needs layout BODY25, not " + layout);
  if (feedback && !fit) throw std::invalid_argument("FusionPipelineOptions: feedback needs fit");
  if (feedback) occupancy.Validate();
  association.Validate();
}

FusionPipelineOptions BodyFeedbackOptions(AssociationOptions association) {
  FusionPipelineOptions options;
  options.association = std::move(association);
  options.fit = options.feedback = true;
  options.fitting.run_stage2 = false;
  options.fitting.threads = 1;
  options.refine_extremities = false;
  return options;
}

FusionPipeline::FusionPipeline(const BodyModel& model, std::vector<Camera> cameras, FusionPipelineOptions options)
    : model_(model),
      cameras_(std::move(cameras)),
      options_((options.Validate(), std::move(options))),
      layout_(LayoutNamed(options_.layout)),
      associator_(cameras_, layout_, options_.association) {
  if (options_.fit) fitter_ = std::make_unique<TotalFitter>(model_, cameras_, options_.fitting);
}

std::vector<Skeleton3D> FusionPipeline::Associate(const FrameDetections& views, AssociationStats* stats) {
  std::vector<Skeleton3D> people = associator_.Process(views, stats);
  ApplyRefinements(people);
  return people;
}

void FusionPipeline::ApplyRefinements(const std::vector<Skeleton3D>& latest) {
  std::vector<PendingRefinement> refinements;
  {
    std::lock_guard lock(refine_mutex_);
    refinements.swap(pending_);
  }
  for (const PendingRefinement& r : refinements)
    for (const Skeleton3D& person : latest) {
      if (person.id != r.at_fit.id) continue;
      const auto [targets, refine] = CarryRefinement(r.fitted, r.refine, r.at_fit, person);
      joints_refined_ += associator_.RefineJoints(person.id, targets, refine);
    }
}

FittedFrame FusionPipeline::Fit(int64_t frame, const std::vector<Skeleton3D>& skeletons,
                                const std::vector<PartObservation>& parts) {
  if (!fitter_) throw std::logic_error("FusionPipeline::Fit: the pipeline was built without fit");
  FittedFrame result;
  result.frame = frame;
  result.bodies = fitter_->Fit(skeletons, parts);
  for (const FittedBody& body : result.bodies) {
    result.people.push_back({body.id, body.params, model_.Pose(body.params, false).joints, {}});
    result.hand_views += body.hand_views;
    result.face_views += body.face_views;
  }
  if (!options_.feedback) return result;
  if (options_.refine_extremities) {
    std::lock_guard lock(refine_mutex_);
    for (size_t i = 0; i < result.bodies.size() && i < skeletons.size(); ++i) {
      auto [joints, refine] = RefinedExtremities(model_, result.bodies[i]);
      pending_.push_back({skeletons[i], std::move(joints), std::move(refine)});
    }
  }
  result.maps = RenderOccupancy(model_, cameras_, result.bodies, options_.occupancy);
  return result;
}

void AttachMaps(const std::vector<OccupancyMap>& maps, FrameDetections* views) {
  for (size_t v = 0; v < views->size() && v < maps.size(); ++v) AttachOccupancy(maps[v], &(*views)[v]);
}

}  // namespace tcap
