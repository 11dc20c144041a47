#include "orchestration/bench_interaction.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tcap
