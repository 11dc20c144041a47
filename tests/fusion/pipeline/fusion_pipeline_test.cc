// The fusion pipeline: the same association as FourDAssociator, fits and feedback maps
// for every frame, and contracts checked at the boundary.
#include "fusion/pipeline/fusion_pipeline.h"

#include <gtest/gtest.h>

#include "common/body_model/builtin_model.h"
#include "synthetic/world.h"

namespace tcap {
namespace {

SyntheticWorldOptions SmallWorld() {
  SyntheticWorldOptions options;
  options.frame_count = 20;
  options.person_count = 2;
  options.camera_count = 4;
  return options;
}

TEST(FusionPipeline, AssociatesExactlyAsTheAssociatorDoes) {
  const SyntheticWorld world(SmallWorld());
  FourDAssociator reference(world.cameras(), world.layout());
  FusionPipeline pipeline(BuiltinBodyModel(), world.cameras(), FusionPipelineOptions{});
  for (int t = 0; t < world.frame_count(); ++t) {
    const SyntheticFrame frame = world.Frame(t);
    const std::vector<Skeleton3D> expected = reference.Process(frame.detections);
    const std::vector<Skeleton3D> people = pipeline.Associate(frame.detections);
    ASSERT_EQ(people.size(), expected.size()) << "frame " << t;
    for (size_t p = 0; p < people.size(); ++p) {
      EXPECT_EQ(people[p].id, expected[p].id);
      EXPECT_EQ((people[p].joints - expected[p].joints).cwiseAbs().maxCoeff(), 0.0) << "frame " << t;
    }
  }
  EXPECT_EQ(pipeline.joints_refined(), 0);
}

// Body feedback as replay runs it: every frame fitted, one occupancy map per camera that
// covers the fitted people, attached to the next frame's candidates.
TEST(FusionPipeline, BodyFeedbackFitsEveryPersonAndMapsEveryView) {
  const SyntheticWorld world(SmallWorld());
  FusionPipeline pipeline(BuiltinBodyModel(), world.cameras(), BodyFeedbackOptions());
  std::vector<OccupancyMap> maps;
  for (int t = 0; t < 6; ++t) {
    FrameDetections views = world.Frame(t).detections;
    AttachMaps(maps, &views);
    EXPECT_EQ(views[0].tau_person_ids.empty(), t == 0) << "frame " << t;  // priors from the second frame on
    const std::vector<Skeleton3D> people = pipeline.Associate(views);
    const FittedFrame fitted = pipeline.Fit(t, people, {});
    EXPECT_EQ(fitted.frame, t);
    ASSERT_EQ(fitted.bodies.size(), people.size());
    ASSERT_EQ(fitted.people.size(), people.size());
    for (size_t p = 0; p < people.size(); ++p) {
      EXPECT_EQ(fitted.people[p].id, people[p].id);
      // The fitted pelvis within 10 cm of the triangulated mid-hip (BODY_25 joint 8), where
      // that was estimated.
      if (people[p].joints(3, 8) > 0) {
        EXPECT_LT((fitted.people[p].joints.col(0) - people[p].joints.col(8).head<3>()).norm(), 0.10)
            << "frame " << t << " person " << p;
      }
    }
    ASSERT_EQ(fitted.maps.size(), world.cameras().size());
    for (const OccupancyMap& map : fitted.maps) EXPECT_EQ(map.person_ids().size(), people.size());
    maps = fitted.maps;
  }
}

TEST(FusionPipeline, ContractsAreCheckedAtTheBoundary) {
  const SyntheticWorld world(SmallWorld());
  FusionPipeline body_only(BuiltinBodyModel(), world.cameras(), FusionPipelineOptions{});
  EXPECT_THROW(body_only.Fit(0, {}, {}), std::logic_error);
  FusionPipelineOptions options;
  options.feedback = true;  // without fit
  EXPECT_THROW(FusionPipeline(BuiltinBodyModel(), world.cameras(), options), std::invalid_argument);
  options = FusionPipelineOptions{};
  options.layout = "COCO17";
  options.fit = true;  // the fit reads BODY_25
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options.layout = "NOPE";
  options.fit = false;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
