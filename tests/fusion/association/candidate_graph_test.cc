#include "fusion/association/candidate_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "common/geometry/ray.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

void ExpectOrderGrowsFromTheRoot(const SkeletonLayout& layout) {
  SCOPED_TRACE(layout.name);
  const LimbGraph g(layout);
  ASSERT_EQ(static_cast<int>(g.order.size()), layout.joint_count());
  EXPECT_EQ(g.order.front(), layout.root);
  EXPECT_EQ(std::set<int>(g.order.begin(), g.order.end()).size(), g.order.size()) << "a permutation";
  for (size_t i = 1; i < g.order.size(); ++i) {
    const int j = g.order[i];
    bool touches_earlier = false;
    for (const auto& [a, b] : layout.limbs) {
      const int other = a == j ? b : (b == j ? a : -1);
      if (other >= 0 && std::find(g.order.begin(), g.order.begin() + i, other) != g.order.begin() + i)
        touches_earlier = true;
    }
    EXPECT_TRUE(touches_earlier) << "joint " << j << " at position " << i;
  }
}

TEST(UnitLimbGraph, OrderStartsAtTheRootAndEveryJointTouchesAnEarlierOne) {
  ExpectOrderGrowsFromTheRoot(Body25Layout());
  ExpectOrderGrowsFromTheRoot(Coco17Layout());
  ExpectOrderGrowsFromTheRoot(Shelf15Layout());
}

TEST(UnitLimbGraph, EveryLimbIsListedAtBothEnds) {
  const SkeletonLayout& layout = Body25Layout();
  const LimbGraph g(layout);
  ASSERT_EQ(static_cast<int>(g.limbs_of_joint.size()), layout.joint_count());
  size_t ends = 0;
  for (const auto& list : g.limbs_of_joint) ends += list.size();
  EXPECT_EQ(ends, 2 * layout.limbs.size());
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    auto has = [&](int joint, int other, bool a_side) {
      for (const LimbEnd& e : g.limbs_of_joint[joint])
        if (e.limb == k && e.other_joint == other && e.is_a_side == a_side) return true;
      return false;
    };
    EXPECT_TRUE(has(a, b, true)) << "limb " << k;
    EXPECT_TRUE(has(b, a, false)) << "limb " << k;
  }
}

TEST(UnitLimbGraph, AJointWithoutLimbsComesLast) {
  SkeletonLayout l;
  l.name = "tiny";
  l.joint_names = {"a", "b", "c", "d"};
  l.parents = {-1, 0, 1, 0};
  l.limbs = {{1, 2}, {0, 1}};
  l.root = 2;
  const LimbGraph g(l);
  EXPECT_EQ(g.order, (std::vector<int>{2, 1, 0, 3}));
}

struct Fixture {
  std::vector<Camera> cameras = unit::Rig(3);
  const SkeletonLayout& layout = Body25Layout();
  FrameDetections Frame() const {
    return unit::ProjectPeople(cameras, layout, {unit::Person(0, 0), unit::Person(1, 0)}, unit::OwnerPaf(0.9, 0.1)).frame;
  }
};

TEST(UnitCandidateGraph, RejectsAWrongViewCount) {
  const Fixture f;
  FrameDetections frame = f.Frame();
  frame.pop_back();
  const std::string message = unit::InvalidArgumentMessage([&] { const CandidateGraph g(f.cameras, f.layout, frame); });
  EXPECT_NE(message.find("2 views"), std::string::npos) << message;
  EXPECT_NE(message.find("3 cameras"), std::string::npos) << message;
}

TEST(UnitCandidateGraph, RejectsAWrongJointCountNamingTheView) {
  const Fixture f;
  FrameDetections frame = f.Frame();
  frame[1].candidates.pop_back();
  const std::string message = unit::InvalidArgumentMessage([&] { const CandidateGraph g(f.cameras, f.layout, frame); });
  EXPECT_NE(message.find("view 1"), std::string::npos) << message;
  EXPECT_NE(message.find("25 joints"), std::string::npos) << message;
  EXPECT_NE(message.find("24"), std::string::npos) << message;
}

TEST(UnitCandidateGraph, RejectsAWrongPafCount) {
  const Fixture f;
  FrameDetections frame = f.Frame();
  frame[2].pafs.pop_back();
  const std::string message = unit::InvalidArgumentMessage([&] { const CandidateGraph g(f.cameras, f.layout, frame); });
  EXPECT_NE(message.find("view 2"), std::string::npos) << message;
  EXPECT_NE(message.find("26 PAF"), std::string::npos) << message;
}

TEST(UnitCandidateGraph, RejectsAPafOfTheWrongShapeNamingViewAndPaf) {
  const Fixture f;
  {
    FrameDetections frame = f.Frame();
    frame[2].pafs[5] = Eigen::MatrixXd::Zero(2, 3);  // limb 5 = (12, 13): 2 x 2 expected
    const std::string message = unit::InvalidArgumentMessage([&] { const CandidateGraph g(f.cameras, f.layout, frame); });
    EXPECT_NE(message.find("view 2"), std::string::npos) << message;
    EXPECT_NE(message.find("PAF 5"), std::string::npos) << message;
  }
  {
    FrameDetections frame = f.Frame();
    frame[0].pafs[9] = frame[0].pafs[9].transpose().eval().topRows(1);  // rows wrong, columns right
    const std::string message = unit::InvalidArgumentMessage([&] { const CandidateGraph g(f.cameras, f.layout, frame); });
    EXPECT_NE(message.find("view 0"), std::string::npos) << message;
    EXPECT_NE(message.find("PAF 9"), std::string::npos) << message;
  }
  {  // A transposed matrix of a limb whose ends have different candidate counts.
    FrameDetections frame = f.Frame();
    frame[1].candidates[4].pop_back();  // RWrist: 1 candidate; limb 9 = (3, 4) must be 2 x 1
    frame[1].pafs[9] = Eigen::MatrixXd::Zero(1, 2);
    const std::string message = unit::InvalidArgumentMessage([&] { const CandidateGraph g(f.cameras, f.layout, frame); });
    EXPECT_NE(message.find("view 1"), std::string::npos) << message;
    EXPECT_NE(message.find("PAF 9"), std::string::npos) << message;
    frame[1].pafs[9] = Eigen::MatrixXd::Zero(2, 1);
    EXPECT_NO_THROW(CandidateGraph(f.cameras, f.layout, frame));
  }
}

TEST(UnitCandidateGraph, RaysPassThroughTheBackProjectedCandidates) {
  const Fixture f;
  const Eigen::Matrix3Xd A = unit::Person(0, 0), B = unit::Person(1, 0);
  const unit::ProjectedFrame pf = unit::ProjectPeople(f.cameras, f.layout, {A, B}, unit::OwnerPaf(0.9, 0.1));
  const CandidateGraph graph(f.cameras, f.layout, pf.frame);
  ASSERT_EQ(graph.view_count(), 3);
  for (int v = 0; v < 3; ++v) {
    for (int j = 0; j < f.layout.joint_count(); ++j) {
      const auto& nodes = graph.Candidates(v, j);
      ASSERT_EQ(nodes.size(), 2u);
      for (int k = 0; k < 2; ++k) {
        const CandidateNode& node = nodes[pf.index[v][k][j]];
        const Eigen::Vector3d X = (k == 0 ? A : B).col(j);
        EXPECT_EQ(node.pixel, pf.frame[v].candidates[j][pf.index[v][k][j]].pixel);
        EXPECT_EQ(node.score, 1.0);
        EXPECT_NEAR(node.ray.direction.norm(), 1.0, 1e-12);
        EXPECT_LT((node.ray.origin - f.cameras[v].center()).norm(), 1e-9);
        EXPECT_LT(PointRayDistance(X, node.ray), 1e-9) << "view " << v << " joint " << j;
        EXPECT_GT(node.ray.direction.dot(X - node.ray.origin), 0.0) << "points away from the camera";
      }
    }
  }
}

TEST(UnitCandidateGraph, PafFromReadsRowsAndColumnsForBothLimbEnds) {
  const Fixture f;
  const SkeletonLayout& layout = f.layout;
  FrameDetections frame;
  for (int v = 0; v < 3; ++v) frame.push_back(ViewDetections::Empty(layout.joint_count(), layout.limb_count()));
  // Limb 9 = (RElbow 3, RWrist 4): 2 elbows (rows) and 3 wrists (columns) in view 1.
  constexpr int kLimb = 9;
  ASSERT_EQ(layout.limbs[kLimb], (std::pair<int, int>{3, 4}));
  for (int c = 0; c < 2; ++c) frame[1].candidates[3].push_back({Eigen::Vector2d(100 + c, 100), 0.9, {}});
  for (int c = 0; c < 3; ++c) frame[1].candidates[4].push_back({Eigen::Vector2d(200 + c, 100), 0.8, {}});
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    frame[1].pafs[k] = Eigen::MatrixXd::Zero(frame[1].candidates[a].size(), frame[1].candidates[b].size());
  }
  Eigen::MatrixXd m(2, 3);
  m << 0.0, 0.1, 0.2, 1.0, 1.1, 1.2;  // m(r, c) = r + c / 10
  frame[1].pafs[kLimb] = m;
  const CandidateGraph graph(f.cameras, layout, frame);
  const LimbGraph limbs(layout);
  auto end_of = [&](int joint) {
    for (const LimbEnd& e : limbs.limbs_of_joint[joint])
      if (e.limb == kLimb) return e;
    ADD_FAILURE() << "no limb end";
    return LimbEnd{};
  };
  const LimbEnd from_elbow = end_of(3), from_wrist = end_of(4);
  EXPECT_TRUE(from_elbow.is_a_side);
  EXPECT_FALSE(from_wrist.is_a_side);
  for (int e = 0; e < 2; ++e) {
    for (int w = 0; w < 3; ++w) {
      EXPECT_DOUBLE_EQ(graph.Paf(1, kLimb, e, w), m(e, w));
      EXPECT_DOUBLE_EQ(graph.PafFrom(1, from_elbow, e, w), m(e, w));
      EXPECT_DOUBLE_EQ(graph.PafFrom(1, from_wrist, w, e), m(e, w));
    }
  }
  EXPECT_TRUE(graph.Candidates(0, 3).empty());
  EXPECT_EQ(graph.Candidates(1, 4).size(), 3u);
  EXPECT_DOUBLE_EQ(graph.Candidates(1, 4)[2].score, 0.8);
}

}  // namespace
}  // namespace tcap
