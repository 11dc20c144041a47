#include "orchestration/bench/bench_total.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/body_model/builtin_model.h"

namespace tcap {
namespace {

TotalCaptureErrors RunScenario(const std::string& scenario, HandFitMode mode, int frames) {
  TotalCaptureRun run;
  run.world.scenario = scenario;
  run.world.frame_count = frames;
  run.mode = mode;
  run.fitting.threads = 1;
  return RunTotalCapture(BuiltinBodyModel(), run);
}

double Hands(const TotalCaptureErrors& e) { return 0.5 * (e.left_hand_mm + e.right_hand_mm); }

// The paper's Fig. 8: regression alone is biased and unaligned, keypoints alone lose the
// fingers they cannot see; initialising from the regression and refining with keypoints
// beats both.
TEST(BenchTotal, TwoStageHandFitBeatsRegressionOnlyAndKeypointsOnly) {
  for (const std::string scenario : {"gestures", "interaction"}) {
    const TotalCaptureErrors regression = RunScenario(scenario, HandFitMode::kRegressionOnly, 40);
    const TotalCaptureErrors keypoints = RunScenario(scenario, HandFitMode::kKeypointsOnly, 40);
    const TotalCaptureErrors two_stage = RunScenario(scenario, HandFitMode::kTwoStage, 40);
    EXPECT_LT(Hands(two_stage), Hands(regression)) << scenario;
    EXPECT_LT(Hands(two_stage), Hands(keypoints)) << scenario;
    EXPECT_LT(two_stage.left_hand_mm, keypoints.left_hand_mm) << scenario;
    EXPECT_LT(two_stage.right_hand_mm, keypoints.right_hand_mm) << scenario;
    // Everybody is tracked and fitted, and the numbers are those of a working system.
    EXPECT_EQ(two_stage.missed_person_frames, 0) << scenario;
    EXPECT_GT(two_stage.hand_observations, 0) << scenario;
    EXPECT_GT(two_stage.face_observations, 0) << scenario;
    EXPECT_LT(two_stage.body_mm, 20.0) << scenario;
    EXPECT_LT(two_stage.face_mm, 10.0) << scenario;
    EXPECT_LT(Hands(two_stage), 15.0) << scenario;
  }
}

// Feedback (Section 6): the fitted hands and face place the wrists and head better than
// body detections alone; fed back into the tracks they refine the skeleton's extremities.
TEST(BenchTotal, FittedHandsAndHeadRefineTheSkeletonsExtremities) {
  TotalCaptureRun run;
  run.world.scenario = "interaction";
  run.world.frame_count = 40;
  run.fitting.threads = 1;
  run.refine_extremities = false;
  const TotalCaptureErrors plain = RunTotalCapture(BuiltinBodyModel(), run);
  run.refine_extremities = true;
  const TotalCaptureErrors refined = RunTotalCapture(BuiltinBodyModel(), run);
  EXPECT_LT(refined.skeleton_wrist_mm, plain.skeleton_wrist_mm);
  EXPECT_LT(refined.skeleton_head_mm, plain.skeleton_head_mm);
  EXPECT_LT(refined.skeleton_body_mm, plain.skeleton_body_mm + 0.2);  // the rest no worse
  EXPECT_EQ(refined.missed_person_frames, 0);
}

TEST(BenchTotal, PrintsTheTableAndRejectsBadArguments) {
  BenchTotalArgs args;
  args.frames = 8;
  args.mode = "two-stage";
  std::ostringstream out, err;
  ASSERT_EQ(RunBenchTotal(args, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("left hand"), std::string::npos);
  EXPECT_NE(out.str().find("two-stage"), std::string::npos);
  args.mode = "both";
  EXPECT_EQ(RunBenchTotal(args, out, err), 2);
  EXPECT_NE(err.str().find("--mode"), std::string::npos);
  args.mode = "all";
  args.scenario = "ballet";
  std::ostringstream err2;
  EXPECT_EQ(RunBenchTotal(args, out, err2), 2);
  EXPECT_NE(err2.str().find("gestures"), std::string::npos);  // lists the known scenarios
}

}  // namespace
}  // namespace tcap
