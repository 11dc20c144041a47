#include "orchestration/bench/bench_interaction.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/body_model/builtin_model.h"

namespace tcap {
namespace {

TEST(BenchInteraction, ScoresAssociationWithAndWithoutFeedback) {
  TotalWorldOptions world;
  world.scenario = "hug";
  world.frame_count = 15;
  const InteractionScore off = RunInteraction(BuiltinBodyModel(), world, false);
  const InteractionScore on = RunInteraction(BuiltinBodyModel(), world, true);
  for (const InteractionScore& s : {off, on}) {
    EXPECT_EQ(s.person_frames, 2 * 10);  // two people, 15 frames minus 5 of warm-up
    EXPECT_EQ(s.missed, 0);
    EXPECT_EQ(s.identity_switches, 0);
    EXPECT_LT(s.joint_mm, 15.0);
    EXPECT_LT(s.wrong_limb_rate, 0.02);
  }
  EXPECT_EQ(off.feedback_ms, 0.0);
  EXPECT_GT(on.feedback_ms, 0.0);
}

// The feedback ablation (Zhang et al., ICCV 2021, Section 6) on close interaction with a
// detector that confuses limbs across people: with feedback, association must be strictly
// better over the scenes (identity switches and wrong limbs), and no scene clearly worse.
TEST(BenchInteraction, FeedbackIsStrictlyBetterOnCloseInteraction) {
  const std::vector<InteractionAblationRow> rows = RunInteractionAblation(
      BuiltinBodyModel(), {"hug", "interaction", "handshake"}, {6, 8}, 60, 1, CloseInteractionDetector());
  int switches_off = 0, switches_on = 0;
  double wrong_off = 0, wrong_on = 0;
  for (const InteractionAblationRow& row : rows) {
    SCOPED_TRACE(row.scenario + " with " + std::to_string(row.views) + " views");
    switches_off += row.off.identity_switches;
    switches_on += row.on.identity_switches;
    wrong_off += row.off.wrong_limb_rate;
    wrong_on += row.on.wrong_limb_rate;
    EXPECT_LE(row.on.identity_switches, row.off.identity_switches);
    EXPECT_LE(row.on.wrong_limb_rate, row.off.wrong_limb_rate + 0.002);  // a limb or two of noise
    EXPECT_EQ(row.on.missed, 0);
  }
  EXPECT_LE(switches_on, switches_off);
  EXPECT_LT(wrong_on + switches_on, wrong_off + switches_off);
  EXPECT_LT(wrong_on, 0.5 * wrong_off) << "feedback should remove most wrong limbs";
}

// Feedback is never worse than without (the paper's claim), on scenes association already
// gets right at Shelf's five views: a hug (wrists seen against the partner's back) and the
// crowd. Masks that divided every candidate among all the people around it took wrists from
// their own tracks there (hug 0.23 % wrong limbs against 0, crowd 2.7 % against 1.7 %).
// "enter" (150 frames: a person walks in beside another and reaches across them) as well.
TEST(BenchInteraction, FeedbackIsNoWorseWhereAssociationIsAlreadyRight) {
  std::vector<InteractionAblationRow> rows =
      RunInteractionAblation(BuiltinBodyModel(), {"hug", "crowd"}, {5}, 60, 1, CloseInteractionDetector());
  for (const InteractionAblationRow& row :
       RunInteractionAblation(BuiltinBodyModel(), {"enter"}, {5}, 150, 1, CloseInteractionDetector()))
    rows.push_back(row);
  for (const InteractionAblationRow& row : rows) {
    SCOPED_TRACE(row.scenario + " with " + std::to_string(row.views) + " views");
    EXPECT_LE(row.on.identity_switches, row.off.identity_switches);
    EXPECT_LE(row.on.wrong_limb_rate, row.off.wrong_limb_rate + 0.001);  // a limb of noise
    EXPECT_LT(row.on.joint_mm, row.off.joint_mm + 0.5);
    EXPECT_EQ(row.on.missed, 0);
  }
}

}  // namespace
}  // namespace tcap
