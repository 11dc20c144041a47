#include "fusion/association/person_proposals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using unit::kNeck;
using unit::kRElbow;
using unit::kRShoulder;
using unit::kRWrist;
constexpr int kViews = 3;
constexpr int kJoints = 25;

struct Scene {
  std::vector<Camera> cameras = unit::Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  std::vector<Eigen::Matrix3Xd> people = {unit::Person(0.0, -0.8, 0.3), unit::Person(0.2, 0.8, -2.0)};
  unit::ProjectedFrame pf;
  explicit Scene(const std::function<double(int, int, int)>& paf = unit::OwnerPaf(0.9, 0.05))
      : pf(unit::ProjectPeople(cameras, layout, people, paf)) {}
};

FreeMask AllFree(const CandidateGraph& graph, int joints) {
  FreeMask free(graph.view_count());
  for (int v = 0; v < graph.view_count(); ++v) {
    free[v].resize(joints);
    for (int j = 0; j < joints; ++j) free[v][j].assign(graph.Candidates(v, j).size(), true);
  }
  return free;
}

/// Every candidate of every joint is in at most one parsed person.
void ExpectDisjoint(const std::vector<ParsedPerson>& people) {
  for (int j = 0; j < kJoints; ++j) {
    std::set<int> used;
    for (const ParsedPerson& p : people)
      if (p.candidate[j] >= 0) {
        EXPECT_TRUE(used.insert(p.candidate[j]).second) << "joint " << j;
      }
  }
}

/// The parsed person holding candidate `c` of the neck, or nullptr.
const ParsedPerson* WithNeck(const std::vector<ParsedPerson>& people, int c) {
  for (const ParsedPerson& p : people)
    if (p.candidate[kNeck] == c) return &p;
  return nullptr;
}

TEST(UnitParseFreeCandidates, GroupsTwoSeparatedPeopleFromPafs) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const LimbGraph limbs(scene.layout);
  const FreeMask free = AllFree(graph, kJoints);
  for (int v = 0; v < 2; ++v) {  // view 1 lists the people in the other order
    const std::vector<ParsedPerson> parsed = ParseFreeCandidates(graph, limbs, v, free, AssociationOptions{});
    ASSERT_EQ(parsed.size(), 2u) << v;
    for (int k = 0; k < 2; ++k) {
      const ParsedPerson* p = WithNeck(parsed, scene.pf.index[v][k][kNeck]);
      ASSERT_NE(p, nullptr) << v << " " << k;
      EXPECT_EQ(p->view, v);
      EXPECT_EQ(p->joint_count, kJoints);
      EXPECT_EQ(p->candidate, scene.pf.index[v][k]) << v << " " << k;
    }
  }
}

TEST(UnitParseFreeCandidates, CrossPafsAboveMinPafDoNotMergeTwoPeople) {
  const Scene scene(unit::OwnerPaf(0.9, 0.5));  // every cross edge passes min_paf = 0.3
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const std::vector<ParsedPerson> parsed =
      ParseFreeCandidates(graph, LimbGraph(scene.layout), 0, AllFree(graph, kJoints), AssociationOptions{});
  ASSERT_EQ(parsed.size(), 2u);
  ExpectDisjoint(parsed);
  for (int k = 0; k < 2; ++k) {
    const ParsedPerson* p = WithNeck(parsed, scene.pf.index[0][k][kNeck]);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->candidate, scene.pf.index[0][k]) << k;
  }
}

TEST(UnitParseFreeCandidates, TheStrongestEdgesWinAndNoPersonGetsTwoCandidatesOfAJoint) {
  // One wrong edge stronger than all right ones: A's elbow to B's wrist.
  auto paf = [](int limb, int a, int b) {
    if (limb == 9 && a == 0 && b == 1) return 0.95;  // limb 9 = (RElbow, RWrist)
    return a == b ? 0.9 : 0.05;
  };
  const Scene scene(paf);
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const std::vector<ParsedPerson> parsed =
      ParseFreeCandidates(graph, LimbGraph(scene.layout), 0, AllFree(graph, kJoints), AssociationOptions{});
  ASSERT_EQ(parsed.size(), 2u);
  ExpectDisjoint(parsed);
  const auto& index = scene.pf.index[0];
  const ParsedPerson* a = WithNeck(parsed, index[0][kNeck]);
  const ParsedPerson* b = WithNeck(parsed, index[1][kNeck]);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->joint_count, kJoints);
  EXPECT_EQ(a->candidate[kRElbow], index[0][kRElbow]);
  EXPECT_EQ(a->candidate[kRWrist], index[1][kRWrist]);  // taken first, kept
  EXPECT_EQ(b->joint_count, kJoints - 1);
  EXPECT_EQ(b->candidate[kRWrist], -1);
  EXPECT_EQ(b->candidate[kRElbow], index[1][kRElbow]);
}

TEST(UnitParseFreeCandidates, DropsPeopleWithTooFewJoints) {
  const std::vector<Camera> cameras = unit::Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  const Eigen::Matrix3Xd A = unit::Person(0, -0.8), C = unit::Person(0, 0.8);
  FrameDetections frame;
  for (int v = 0; v < kViews; ++v) {
    unit::ViewBuilder b(layout);
    for (int j = 0; j < kJoints; ++j) b.Add(j, unit::ProjectOrDie(cameras[v], A.col(j)), 0);
    for (int j : {kRShoulder, kRElbow, kRWrist}) b.Add(j, unit::ProjectOrDie(cameras[v], C.col(j)), 1);  // an arm
    frame.push_back(b.Build(unit::OwnerPaf(0.9, 0.0)));
  }
  const CandidateGraph graph(cameras, layout, frame);
  const LimbGraph limbs(layout);
  AssociationOptions o;  // min_parsed_joints = 5
  std::vector<ParsedPerson> parsed = ParseFreeCandidates(graph, limbs, 0, AllFree(graph, kJoints), o);
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_EQ(parsed[0].joint_count, kJoints);
  o.min_parsed_joints = 3;
  parsed = ParseFreeCandidates(graph, limbs, 0, AllFree(graph, kJoints), o);
  ASSERT_EQ(parsed.size(), 2u);
  const ParsedPerson& arm = parsed[0].joint_count == 3 ? parsed[0] : parsed[1];
  EXPECT_EQ(arm.joint_count, 3);
  for (int j : {kRShoulder, kRElbow, kRWrist}) EXPECT_EQ(arm.candidate[j], 1) << j;
}

TEST(UnitParseFreeCandidates, TheFreeMaskExcludesCandidates) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const LimbGraph limbs(scene.layout);
  const auto& index = scene.pf.index[0];
  {  // Person 0 claimed entirely: only person 1 is left.
    FreeMask free = AllFree(graph, kJoints);
    for (int j = 0; j < kJoints; ++j) free[0][j][index[0][j]] = false;
    const std::vector<ParsedPerson> parsed = ParseFreeCandidates(graph, limbs, 0, free, AssociationOptions{});
    ASSERT_EQ(parsed.size(), 1u);
    EXPECT_EQ(parsed[0].candidate, index[1]);
  }
  {  // Person 0's elbow claimed: the wrist, reachable only through it, goes too.
    FreeMask free = AllFree(graph, kJoints);
    free[0][kRElbow][index[0][kRElbow]] = false;
    const std::vector<ParsedPerson> parsed = ParseFreeCandidates(graph, limbs, 0, free, AssociationOptions{});
    ASSERT_EQ(parsed.size(), 2u);
    const ParsedPerson* p = WithNeck(parsed, index[0][kNeck]);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->joint_count, kJoints - 2);
    EXPECT_EQ(p->candidate[kRElbow], -1);
    EXPECT_EQ(p->candidate[kRWrist], -1);
    EXPECT_EQ(p->candidate[kRShoulder], index[0][kRShoulder]);
    ExpectDisjoint(parsed);
  }
  {  // The mask of another view does not matter.
    FreeMask free = AllFree(graph, kJoints);
    for (int j = 0; j < kJoints; ++j) free[1][j].assign(free[1][j].size(), false);
    EXPECT_EQ(ParseFreeCandidates(graph, limbs, 0, free, AssociationOptions{}).size(), 2u);
    EXPECT_TRUE(ParseFreeCandidates(graph, limbs, 1, free, AssociationOptions{}).empty());
  }
}

/// Person k as parsed in view v, restricted to `joints` (all when empty).
ParsedPerson Parsed(const Scene& scene, int v, int k, std::vector<int> joints = {}) {
  ParsedPerson p;
  p.view = v;
  p.candidate.assign(kJoints, -1);
  if (joints.empty())
    for (int j = 0; j < kJoints; ++j) joints.push_back(j);
  for (int j : joints) p.candidate[j] = scene.pf.index[v][k][j];
  p.joint_count = static_cast<int>(joints.size());
  return p;
}

std::vector<int> Range(int from, int to) {
  std::vector<int> r;
  for (int j = from; j < to; ++j) r.push_back(j);
  return r;
}

TEST(UnitMatchAcrossViews, PairsTheSamePersonAcrossThreeViewsAndKeepsTwoPeopleApart) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const std::vector<ParsedPerson> parsed = {Parsed(scene, 0, 1), Parsed(scene, 1, 0), Parsed(scene, 2, 1),
                                            Parsed(scene, 0, 0), Parsed(scene, 1, 1), Parsed(scene, 2, 0)};
  const std::vector<PersonProposal> proposals = MatchAcrossViews(graph, parsed, AssociationOptions{});
  ASSERT_EQ(proposals.size(), 2u);
  std::set<int> people_found;
  for (const PersonProposal& p : proposals) {
    EXPECT_EQ(p.view_count, 3);
    ASSERT_EQ(p.candidate.size(), 3u);
    const int k = p.candidate[0][kNeck] == scene.pf.index[0][0][kNeck] ? 0 : 1;
    people_found.insert(k);
    for (int v = 0; v < kViews; ++v) EXPECT_EQ(p.candidate[v], scene.pf.index[v][k]) << "view " << v << " person " << k;
  }
  EXPECT_EQ(people_found.size(), 2u);
}

TEST(UnitMatchAcrossViews, DifferentPeopleDoNotMatch) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  EXPECT_TRUE(MatchAcrossViews(graph, {Parsed(scene, 0, 0), Parsed(scene, 1, 1)}, AssociationOptions{}).empty());
  EXPECT_TRUE(MatchAcrossViews(graph, {}, AssociationOptions{}).empty());
}

TEST(UnitMatchAcrossViews, TooFewCommonJointsGiveNoMatch) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const AssociationOptions o;  // min_common_joints = 4
  // Joints 0-5 against 2-8: four in common, a match.
  std::vector<PersonProposal> p = MatchAcrossViews(graph, {Parsed(scene, 0, 0, Range(0, 6)), Parsed(scene, 1, 0, Range(2, 9))}, o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].view_count, 2);
  EXPECT_EQ(p[0].candidate[2], std::vector<int>(kJoints, -1));
  // Joints 0-5 against 3-8: three in common, no match.
  p = MatchAcrossViews(graph, {Parsed(scene, 0, 0, Range(0, 6)), Parsed(scene, 1, 0, Range(3, 9))}, o);
  EXPECT_TRUE(p.empty());
}

TEST(UnitMatchAcrossViews, AtMostOne2DPersonPerViewAndEnoughViews) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  AssociationOptions o;
  // Person 0 parsed twice in view 0: only one copy joins the view-1 parse.
  std::vector<PersonProposal> p = MatchAcrossViews(graph, {Parsed(scene, 0, 0), Parsed(scene, 0, 0), Parsed(scene, 1, 0)}, o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].view_count, 2);
  // Also when every score would pass (min_match_score 0): never two parses of one view.
  AssociationOptions lenient = o;
  lenient.min_match_score = 0.0;
  p = MatchAcrossViews(graph, {Parsed(scene, 0, 0), Parsed(scene, 0, 0), Parsed(scene, 1, 0)}, lenient);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].view_count, 2);
  // More views first.
  p = MatchAcrossViews(graph, {Parsed(scene, 0, 1), Parsed(scene, 1, 1), Parsed(scene, 0, 0), Parsed(scene, 1, 0),
                               Parsed(scene, 2, 0)}, o);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].view_count, 3);
  EXPECT_EQ(p[0].candidate[2], scene.pf.index[2][0]);
  EXPECT_EQ(p[1].view_count, 2);
  // A person seen in fewer than min_birth_views views is not proposed.
  o.min_birth_views = 3;
  p = MatchAcrossViews(graph, {Parsed(scene, 0, 1), Parsed(scene, 1, 1), Parsed(scene, 0, 0), Parsed(scene, 1, 0),
                               Parsed(scene, 2, 0)}, o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].candidate[0], scene.pf.index[0][0]);
}

TEST(UnitDenyingViews, ViewsThatSeeWhereAProposalIsAndDetectNothingThereDenyIt) {
  const unit::OnePersonScene scene;  // four views, all seeing the person
  PersonProposal proposal;  // the person matched in views 0 and 1
  proposal.candidate.assign(unit::OnePersonScene::kViews, std::vector<int>(kJoints, -1));
  proposal.candidate[0] = proposal.candidate[1] = std::vector<int>(kJoints, 0);
  proposal.view_count = 2;
  const auto denying = [&](const FrameDetections& frame, int min_joints) {
    const CandidateGraph graph(scene.cameras, scene.layout, frame);
    const TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, proposal.candidate, {});
    return DenyingViews(scene.cameras, graph, proposal, s, min_joints, 30.0);
  };
  FrameDetections frame = scene.Project(scene.X);
  EXPECT_EQ(denying(frame, 5), 0) << "views 2 and 3 detect the person";
  for (int v : {2, 3}) frame[v] = ViewDetections::Empty(scene.layout.joint_count(), scene.layout.limb_count());
  EXPECT_EQ(denying(frame, 5), 2) << "views 2 and 3 see the place and detect nothing";
  EXPECT_EQ(denying(frame, kJoints + 1), 0) << "fewer joints inside than asked for";
  // One joint detected where the proposal puts it is enough for a view to not deny it.
  const FrameDetections seen = scene.Project(scene.X);
  const auto detect_neck = [&](int v) {
    frame[v].candidates[kNeck] = seen[v].candidates[kNeck];
    for (size_t k = 0; k < frame[v].pafs.size(); ++k) {
      const auto [a, b] = scene.layout.limbs[k];
      frame[v].pafs[k] = Eigen::MatrixXd::Zero(frame[v].candidates[a].size(), frame[v].candidates[b].size());
    }
  };
  detect_neck(3);
  EXPECT_EQ(denying(frame, 5), 1);
  // A view the proposal uses does not count, whatever it detects: view 2's one neck, 200 px
  // off, denies the proposal until the proposal takes it.
  detect_neck(2);
  frame[2].candidates[kNeck][0].pixel.x() += 200;
  EXPECT_EQ(denying(frame, 5), 1);
  proposal.candidate[2][kNeck] = 0;
  EXPECT_EQ(denying(frame, 5), 0);
}

}  // namespace
}  // namespace tcap
