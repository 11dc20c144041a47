// Shelf regression: replays the real Shelf detections through 4D association and tracking
// and scores PCP on the ground-truth frames 0-149 (FORMAT.md 7).
#include <gtest/gtest.h>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "eval/shelf_gt_io.h"
#include "eval/shelf_pcp.h"
#include "common/body_model/builtin_model.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/pipeline/fusion_pipeline.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

class ShelfRegression : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::vector<Camera> cameras = LoadCalibration(kShelf + "/calibration.json");
    const std::vector<FrameDetections> frames = LoadDetectionSequence(kShelf + "/detection", cameras);
    gt_ = new ShelfGroundTruth(LoadShelfGroundTruth(kShelf + "/gt_dev.txt"));
    FourDAssociator associator(cameras, Body25Layout());
    predictions_ = new std::vector<std::vector<Skeleton3D>>();
    for (const FrameDetections& frame : frames) predictions_->push_back(associator.Process(frame));
    report_ = new ShelfReport(EvaluateShelf(*gt_, *predictions_, ShelfEvalOptions{}));
  }
  static void TearDownTestSuite() {
    delete report_;
    delete predictions_;
    delete gt_;
  }
  static double Mean(PcpRule rule) { return report_->tables[static_cast<int>(rule)].a123_mean; }

  static ShelfGroundTruth* gt_;
  static std::vector<std::vector<Skeleton3D>>* predictions_;
  static ShelfReport* report_;
};
ShelfGroundTruth* ShelfRegression::gt_ = nullptr;
std::vector<std::vector<Skeleton3D>>* ShelfRegression::predictions_ = nullptr;
ShelfReport* ShelfRegression::report_ = nullptr;

TEST_F(ShelfRegression, ScoresEveryGroundTruthFrame) {
  EXPECT_EQ(report_->frames_scored, 150);
  EXPECT_EQ(predictions_->size(), 301u);
}

TEST_F(ShelfRegression, LenientPcpBeatsTheReference) {
  // The 4D-association reference scores 98.14 (A1-A3 mean) on frames 0-149.
  EXPECT_GT(Mean(PcpRule::kLenient), 0.9814);
}

TEST_F(ShelfRegression, StrictPcpBeatsTheReference) {
  // The reference's strict A1-A3 mean over all frames is 92.5.
  EXPECT_GT(Mean(PcpRule::kStrict), 0.95);
}

TEST_F(ShelfRegression, NobodyAnnotatedIsMissed) {
  EXPECT_NEAR(Mean(PcpRule::kMissedCounts), Mean(PcpRule::kLenient), 1e-12);
  for (const ActorDiagnostics& actor : report_->actors) EXPECT_EQ(actor.matched_frames, actor.gt_frames);
}

TEST_F(ShelfRegression, NoIdentitySwitch) {
  EXPECT_EQ(report_->total_id_switches, 0);
  for (const ActorDiagnostics& actor : report_->actors) EXPECT_EQ(actor.id_switches, 0) << "actor " << actor.actor_id;
}

// The paper's feedback ablation on Shelf (Section 6: 97.6 -> 98.1): with the fitted bodies'
// visibility masks weighing the tracking edges (Eq. 6), no actor may lose PCP.
TEST(ShelfFeedback, FeedbackLosesOnNoActor) {
  const std::vector<Camera> cameras = LoadCalibration(kShelf + "/calibration.json");
  std::vector<FrameDetections> frames = LoadDetectionSequence(kShelf + "/detection", cameras);
  frames.resize(150);
  const ShelfGroundTruth gt = LoadShelfGroundTruth(kShelf + "/gt_dev.txt");
  FourDAssociator plain(cameras, Body25Layout());
  FusionPipeline with_feedback(BuiltinBodyModel(), cameras, BodyFeedbackOptions());
  std::vector<std::vector<Skeleton3D>> without, with;
  std::vector<OccupancyMap> maps;
  int frames_with_priors = 0;
  for (size_t t = 0; t < frames.size(); ++t) {
    without.push_back(plain.Process(frames[t]));
    FrameDetections primed = frames[t];
    AttachMaps(maps, &primed);
    frames_with_priors += !primed[0].tau_person_ids.empty();
    with.push_back(with_feedback.Associate(primed));
    maps = with_feedback.Fit(static_cast<int64_t>(t), with.back(), {}).maps;
  }
  EXPECT_EQ(frames_with_priors, 149);  // every frame after the first carries masks
  const ShelfReport a = EvaluateShelf(gt, without, ShelfEvalOptions{});
  const ShelfReport b = EvaluateShelf(gt, with, ShelfEvalOptions{});
  for (int rule : {static_cast<int>(PcpRule::kLenient), static_cast<int>(PcpRule::kStrict)}) {
    const PcpTable& ta = a.tables[rule];
    const PcpTable& tb = b.tables[rule];
    ASSERT_EQ(ta.actors.size(), tb.actors.size());
    for (size_t k = 0; k < ta.actors.size(); ++k) {
      if (ta.actors[k].count == 0) continue;  // not in the scored frames (A2)
      EXPECT_GE(tb.actors[k].average, ta.actors[k].average - 1e-12) << "rule " << rule << " actor " << k;
    }
    EXPECT_GT(tb.a123_mean, rule == static_cast<int>(PcpRule::kLenient) ? 0.9814 : 0.95);
  }
  EXPECT_EQ(b.total_id_switches, 0);
}

}  // namespace
}  // namespace tcap
