#include "eval/shelf_pcp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "eval/shelf_gt_io.h"
#include "tests/eval/shelf_test_util.h"

namespace tcap {
namespace {

using testing::MakeBody25FromGt;
using testing::MakeStandingGt;

constexpr int kLLA = 2;  // L lower arm, Shelf 10-11 = BODY_25 LElbow 6 - LWrist 7
constexpr int kHead = 8;

const ActorPcp& Row(const ShelfReport& r, PcpRule rule, int id) {
  for (const ActorPcp& a : r.tables[static_cast<int>(rule)].actors)
    if (a.actor_id == id) return a;
  throw std::runtime_error("actor not in report");
}

ShelfEvalOptions Reference() {
  ShelfEvalOptions o;
  o.head = HeadModelKind::kReference;
  return o;
}

// One frame, one actor, one prediction.
ShelfReport ScoreOne(const ShelfPerson& gt, const Skeleton3D& pred, ShelfEvalOptions o = Reference()) {
  return EvaluateShelf({{gt}}, {{pred}}, o);
}

// Offsets BODY_25 joint j of s by `distance` along a direction orthogonal to nothing in particular.
void Move(Skeleton3D& s, int j, double distance) {
  s.joints.col(j).head<3>() += distance * Eigen::Vector3d(1, 2, -2) / 3.0;
}

TEST(MetricsShelfPcp, GroundTruthCopyScoresOneOnEveryLimb) {
  const ShelfPerson gt = MakeStandingGt(0, 0.5, 1.0);
  for (HeadModelKind head : {HeadModelKind::kReference, HeadModelKind::kHeadFrame}) {
    ShelfEvalOptions o;
    o.head = head;
    const ShelfReport r = ScoreOne(gt, MakeBody25FromGt(gt, 4), o);
    for (int rule = 0; rule < kPcpRuleCount; ++rule) {
      const ActorPcp& a = Row(r, static_cast<PcpRule>(rule), 0);
      EXPECT_EQ(a.count, 1);
      for (int l = 0; l < kShelfLimbCount; ++l)
        if (l != kHead || head == HeadModelKind::kReference) {
          EXPECT_EQ(a.correct[l], 1) << "limb " << l;
        }
    }
    EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 0).rate[0], 1.0);
  }
  const ShelfReport r = ScoreOne(gt, MakeBody25FromGt(gt, 4));
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 0).average, 1.0);
  EXPECT_DOUBLE_EQ(r.tables[0].a123_mean, 1.0);
  for (int j = 0; j < 15; ++j) EXPECT_NEAR(r.actors[0].median_joint_error[j], 0.0, 1e-12) << j;
}

TEST(MetricsShelfPcp, WristOffByMoreThanTheLimbFlipsOnlyThatLimbInBothRules) {
  const ShelfPerson gt = MakeStandingGt(0, 0.0, 0.0);
  const double l = (gt.joints.col(10) - gt.joints.col(11)).norm();
  Skeleton3D pred = MakeBody25FromGt(gt, 0);
  Move(pred, 7, 1.2 * l);  // sum of endpoint errors 1.2 l > l: wrong under the lenient rule too
  const ShelfReport r = ScoreOne(gt, pred);
  for (PcpRule rule : {PcpRule::kLenient, PcpRule::kStrict})
    for (int limb = 0; limb < kShelfLimbCount; ++limb)
      EXPECT_EQ(Row(r, rule, 0).correct[limb], limb == kLLA ? 0 : 1) << PcpRuleName(rule) << " limb " << limb;
}

TEST(MetricsShelfPcp, WristOffBySixTenthsFailsStrictOnlyForThatLimb) {
  // 0.6 l on one endpoint: mean error 0.3 l passes the reference rule, the strict rule fails.
  const ShelfPerson gt = MakeStandingGt(0, 0.0, 0.0);
  const double l = (gt.joints.col(10) - gt.joints.col(11)).norm();
  Skeleton3D pred = MakeBody25FromGt(gt, 0);
  Move(pred, 7, 0.6 * l);
  const ShelfReport r = ScoreOne(gt, pred);
  for (int limb = 0; limb < kShelfLimbCount; ++limb) {
    EXPECT_EQ(Row(r, PcpRule::kStrict, 0).correct[limb], limb == kLLA ? 0 : 1) << limb;
    EXPECT_EQ(Row(r, PcpRule::kLenient, 0).correct[limb], 1) << limb;
  }
}

TEST(MetricsShelfPcp, LenientPassesWhereStrictFails) {
  const ShelfPerson gt = MakeStandingGt(0, 0.0, 0.0);
  const double l = (gt.joints.col(10) - gt.joints.col(11)).norm();
  Skeleton3D pred = MakeBody25FromGt(gt, 0);
  Move(pred, 7, 0.7 * l);  // wrist 0.7 l
  Move(pred, 6, 0.1 * l);  // elbow 0.1 l (also an endpoint of the upper arm, still fine)
  const Shelf15Pose p = Body25ToShelf15(pred, HeadModelKind::kReference);
  EXPECT_TRUE(ShelfLimbCorrect(p, gt.joints, kLLA, false));
  EXPECT_FALSE(ShelfLimbCorrect(p, gt.joints, kLLA, true));
  const ShelfReport r = ScoreOne(gt, pred);
  EXPECT_EQ(Row(r, PcpRule::kLenient, 0).correct[kLLA], 1);
  EXPECT_EQ(Row(r, PcpRule::kStrict, 0).correct[kLLA], 0);
  EXPECT_EQ(Row(r, PcpRule::kStrict, 0).correct[0], 1);  // LUA: elbow 0.1 l_lower off
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kStrict, 0).average, 0.9);
}

TEST(MetricsShelfPcp, MatchingFollowsPositionsAndCountsIdentitySwitches) {
  const ShelfPerson a = MakeStandingGt(0, 0.0, 0.0), b = MakeStandingGt(1, 2.0, 0.0);
  ShelfGroundTruth gt;
  std::vector<std::vector<Skeleton3D>> pred;
  // Prediction ids of the skeleton placed on actor 0 per frame; the other one is on actor 1.
  // Frame 4 has only actor 1's prediction, so actor 0 is unmatched there (not a "frame").
  const int on_a[] = {5, 5, 5, 7, 7, -1, 5, 5};
  for (int f = 0; f < 8; ++f) {
    gt.push_back({b, a});  // GT order must not matter
    std::vector<Skeleton3D> frame;
    if (on_a[f] >= 0) frame.push_back(MakeBody25FromGt(a, on_a[f]));
    frame.push_back(MakeBody25FromGt(b, on_a[f] == 7 ? 5 : 7));
    pred.push_back(frame);
  }
  const ShelfReport r = EvaluateShelf(gt, pred, Reference());
  ASSERT_EQ(r.actors.size(), 2u);
  EXPECT_EQ(r.actors[0].actor_id, 0);
  EXPECT_EQ(r.actors[0].matched_frames, 7);
  EXPECT_EQ(r.actors[0].gt_frames, 8);
  EXPECT_EQ(r.actors[0].id_switches, 2);  // 5 5 5 7 7 | 5 5
  EXPECT_EQ(r.actors[1].id_switches, 2);  // 7 7 7 5 5 7 7 7
  EXPECT_EQ(r.total_id_switches, 4);
  EXPECT_EQ(r.actors[0].matched_ids[3], std::make_pair(3, 7));
  // Matching is by position, so every matched limb is correct despite the id swaps.
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 0).average, 1.0);
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 1).average, 1.0);
}

TEST(MetricsShelfPcp, UnmatchedGtIsSkippedLenientlyButCountsInMissedCounts) {
  const ShelfPerson a = MakeStandingGt(0, 0.0, 0.0), b = MakeStandingGt(1, 2.0, 0.0);
  // Frame 0: both predicted. Frame 1: only actor 1 predicted, so actor 0 is unmatched.
  const ShelfGroundTruth gt = {{a, b}, {a, b}};
  const std::vector<std::vector<Skeleton3D>> pred = {{MakeBody25FromGt(a, 0), MakeBody25FromGt(b, 1)},
                                                     {MakeBody25FromGt(b, 1)}};
  const ShelfReport r = EvaluateShelf(gt, pred, Reference());
  EXPECT_EQ(Row(r, PcpRule::kLenient, 0).count, 1);
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 0).average, 1.0);
  EXPECT_EQ(Row(r, PcpRule::kStrict, 0).count, 1);
  EXPECT_EQ(Row(r, PcpRule::kMissedCounts, 0).count, 2);
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kMissedCounts, 0).average, 0.5);
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kMissedCounts, 1).average, 1.0);
  EXPECT_DOUBLE_EQ(r.tables[static_cast<int>(PcpRule::kMissedCounts)].a123_mean, 0.75);
  EXPECT_DOUBLE_EQ(r.tables[static_cast<int>(PcpRule::kLenient)].a123_mean, 1.0);
  // Actor 2 never appears: left out of the mean, and the report says so.
  EXPECT_EQ(r.tables[0].a123_left_out, std::vector<int>{2});
  bool noted = false;
  for (const std::string& n : r.notes) noted |= n.find("A3") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(MetricsShelfPcp, ExtraPredictionsAreNotPenalisedAndFarMatchesAreScored) {
  const ShelfPerson a = MakeStandingGt(0, 0.0, 0.0);
  Skeleton3D far = MakeBody25FromGt(a, 3);
  far.joints.topRows<3>().colwise() += Eigen::Vector3d(5, 0, 0);
  // With the correct one present the far one is an ignored extra...
  ShelfReport r = EvaluateShelf({{a}}, {{far, MakeBody25FromGt(a, 9)}}, Reference());
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 0).average, 1.0);
  EXPECT_EQ(r.actors[0].matched_ids[0].second, 9);
  // ...and alone it is still matched (no gate) and scores 0.
  r = EvaluateShelf({{a}}, {{far}}, Reference());
  EXPECT_EQ(Row(r, PcpRule::kLenient, 0).count, 1);
  EXPECT_DOUBLE_EQ(Row(r, PcpRule::kLenient, 0).average, 0.0);
}

TEST(MetricsShelfPcp, FrameRangeIsClippedToThePredictions) {
  const ShelfPerson a = MakeStandingGt(0, 0.0, 0.0);
  const ShelfGroundTruth gt(5, std::vector<ShelfPerson>{a});
  const std::vector<std::vector<Skeleton3D>> pred(3, std::vector<Skeleton3D>{MakeBody25FromGt(a, 0)});
  ShelfEvalOptions o = Reference();
  o.first_frame = 1;
  const ShelfReport r = EvaluateShelf(gt, pred, o);
  EXPECT_EQ(r.first_frame, 1);
  EXPECT_EQ(r.last_frame, 2);
  EXPECT_EQ(r.frames_scored, 2);
  EXPECT_EQ(Row(r, PcpRule::kLenient, 0).count, 2);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("overlap"), std::string::npos);
}

TEST(MetricsShelfPcp, PrinterAndJsonCarryTheNumbers) {
  const ShelfPerson a = MakeStandingGt(0, 0.0, 0.0), d = MakeStandingGt(3, 2.0, 0.0);
  Skeleton3D pred = MakeBody25FromGt(a, 0);
  Move(pred, 7, 0.6 * (a.joints.col(10) - a.joints.col(11)).norm());
  const ShelfReport r = EvaluateShelf({{a, d}}, {{pred, MakeBody25FromGt(d, 1)}}, Reference());
  std::ostringstream text;
  PrintShelfReport(r, text);
  const std::string s = text.str();
  EXPECT_NE(s.find("strict rule"), std::string::npos);
  EXPECT_NE(s.find("A1 (0)"), std::string::npos);
  EXPECT_NE(s.find("LUA"), std::string::npos);
  EXPECT_NE(s.find("0.9000"), std::string::npos);  // strict average of A1
  EXPECT_NE(s.find("A1-A3 mean"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(ShelfReportToJson(r));
  EXPECT_DOUBLE_EQ(j["pcp"]["strict"]["actors"][0]["rates"]["LLA"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["pcp"]["lenient"]["a123_mean"].get<double>(), 1.0);
  EXPECT_EQ(j["pcp"]["lenient"]["actors"][1]["id"].get<int>(), 3);
  EXPECT_EQ(j["pcp"]["lenient"]["a123_left_out"], nlohmann::json({1, 2}));
  EXPECT_EQ(j["actors"][0]["matched_ids"][0], nlohmann::json({0, 0}));
  EXPECT_EQ(j["head_model"]["kind"], "reference");
}

TEST(MetricsShelfPcp, HeadFitOnMatchedPairsReproducesGroundTruthHeads) {
  // Matched pairs from EvaluateShelf's matching feed FitHeadModel.
  ShelfGroundTruth gt;
  std::vector<std::vector<Skeleton3D>> pred;
  for (int f = 0; f < 6; ++f) {
    const ShelfPerson a = MakeStandingGt(0, 0.3 * f, 0.0), b = MakeStandingGt(2, 0.3 * f, 2.0);
    gt.push_back({a, b});
    pred.push_back({MakeBody25FromGt(b, 1), MakeBody25FromGt(a, 0)});
  }
  const auto matched = CollectShelfMatches(gt, pred, Reference());
  ASSERT_EQ(matched.size(), 12u);
  for (const auto& [s, g] : matched) EXPECT_EQ(s.id, g.id == 0 ? 0 : 1);
  const HeadModel m = FitHeadModel(matched);
  ShelfEvalOptions o;
  o.head_model = m;
  const ShelfReport r = EvaluateShelf(gt, pred, o);
  for (const ActorDiagnostics& d : r.actors) {
    EXPECT_LT(d.median_joint_error[12], 1e-9);
    EXPECT_LT(d.median_joint_error[13], 1e-9);
  }
}

TEST(MetricsShelfPcp, RealGroundTruthCopiedScoresOneOnBodyLimbs) {
  const std::string path = std::string(TCAP_SHARED_DIR) + "/data/shelf/gt_dev.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const ShelfGroundTruth gt = LoadShelfGroundTruth(path);
  std::vector<std::vector<Skeleton3D>> pred(gt.size());
  for (size_t f = 0; f < gt.size(); ++f)
    for (const ShelfPerson& p : gt[f]) pred[f].push_back(MakeBody25FromGt(p, 10 + p.id));
  const ShelfReport r = EvaluateShelf(gt, pred, ShelfEvalOptions{});
  EXPECT_EQ(r.frames_scored, 150);
  EXPECT_EQ(r.total_id_switches, 0);
  for (const ActorPcp& a : r.tables[0].actors) {
    EXPECT_GT(a.count, 0);
    for (int l = 0; l < 8; ++l) EXPECT_EQ(a.correct[l], a.count) << "actor " << a.actor_id << " limb " << l;
  }
}

}  // namespace
}  // namespace tcap
