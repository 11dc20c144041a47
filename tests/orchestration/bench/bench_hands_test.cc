#include "orchestration/bench/bench_hands.h"

#include <gtest/gtest.h>

#include "common/body_model/builtin_model.h"

namespace tcap {
namespace {

HandBootstrapResult RunScenario(const std::string& scenario, BootstrapMode mode) {
  HandBootstrapRun run;
  run.world.scenario = scenario;
  run.world.frame_count = 40;
  run.bootstrap.mode = mode;
  run.fitting.threads = 1;
  return RunHandBootstrap(BuiltinBodyModel(), run);
}

// The paper's first contribution against the per-wrist crops of FrankMocap-style systems,
// on every hard scene: hands shaking, clapping next to someone, arms crossed and near the
// other's face, and 20-pixel hands.
TEST(BenchHands, BootstrappingBeatsThePerWristBaselineOnEveryHardScenario) {
  for (const std::string& scenario : HandScenarioNames()) {
    const HandBootstrapResult nms = RunScenario(scenario, BootstrapMode::kDoubleCheck);
    const HandBootstrapResult baseline = RunScenario(scenario, BootstrapMode::kPerWristBaseline);
    ASSERT_GT(nms.hands_retained, 50) << scenario;
    EXPECT_GT(nms.HandAccuracy(), baseline.HandAccuracy() + 0.05) << scenario;
    EXPECT_GT(nms.HandAccuracy(), 0.9) << scenario;
    // The hand detector misses some hands the loose per-wrist crop still shows (small ones).
    EXPECT_GE(nms.HandRecall(), baseline.HandRecall() - 0.05) << scenario;
    EXPECT_LE(nms.hand_mm, baseline.hand_mm + 0.5) << scenario;
    EXPECT_GE(nms.FaceAccuracy(), baseline.FaceAccuracy()) << scenario;
    EXPECT_LE(nms.face_mm, baseline.face_mm + 0.1) << scenario;
  }
}

}  // namespace
}  // namespace tcap
