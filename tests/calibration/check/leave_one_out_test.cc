#include "calibration/check/leave_one_out.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

/// Two standing people seen exactly by a five-camera ring, and the same as 3D skeletons
/// (confidence 1) for the fused result.
struct TwoPeople {
  std::vector<Camera> cameras = unit::Rig(5);
  std::vector<Eigen::Matrix3Xd> bodies = {unit::Person(0.6, 0.2, 0.3), unit::Person(-0.7, -0.4, 2.0)};
  FrameDetections views = unit::ProjectPeople(cameras, Body25Layout(), bodies, unit::OwnerPaf(0.9, 0.0)).frame;
  std::vector<Skeleton3D> people() const {
    std::vector<Skeleton3D> out;
    for (size_t k = 0; k < bodies.size(); ++k) {
      Skeleton3D s;
      s.id = static_cast<int>(k);
      s.joints.resize(4, bodies[k].cols());
      s.joints.topRows(3) = bodies[k];
      s.joints.row(3).setOnes();
      out.push_back(s);
    }
    return out;
  }
};

size_t Total(const std::vector<std::vector<Eigen::Vector2d>>& residuals) {
  size_t n = 0;
  for (const auto& r : residuals) n += r.size();
  return n;
}

TEST(UnitLeaveOneOut, ExactDetectionsHaveZeroResidualsInEveryCamera) {
  const TwoPeople scene;
  const auto residuals = LeaveOneOutResiduals(scene.cameras, scene.views, scene.people());
  ASSERT_EQ(residuals.size(), 5u);
  for (size_t c = 0; c < residuals.size(); ++c) {
    // Every joint of both people lies in every view of the ring.
    EXPECT_EQ(residuals[c].size(), 2u * 25u) << c;
    for (const Eigen::Vector2d& r : residuals[c]) EXPECT_LT(r.norm(), 1e-6) << c;
  }
}

TEST(UnitLeaveOneOut, AShiftedCameraShowsItsShiftAndTheOthersNoneOnceItIsUntrusted) {
  TwoPeople scene;
  const Eigen::Vector2d shift(9.0, -4.0);
  for (auto& joint : scene.views[2].candidates)
    for (JointCandidate& c : joint) c.pixel += shift;
  // Trusted, camera 2 helps triangulate the others' points and pulls their residuals too.
  const auto trusted = LeaveOneOutResiduals(scene.cameras, scene.views, scene.people());
  double leak = 0;
  for (const Eigen::Vector2d& r : trusted[0]) leak = std::max(leak, r.norm());
  EXPECT_GT(leak, 0.5);
  const auto residuals =
      LeaveOneOutResiduals(scene.cameras, scene.views, scene.people(), {}, {false, false, true, false, false});
  ASSERT_EQ(residuals[2].size(), 50u);
  for (const Eigen::Vector2d& r : residuals[2]) EXPECT_LT((r - shift).norm(), 1e-6);
  for (size_t c : {0, 1, 3, 4})
    for (const Eigen::Vector2d& r : residuals[c]) EXPECT_LT(r.norm(), 1e-6) << c;
}

TEST(UnitLeaveOneOut, WeakKeypointsAndKeypointsInTooFewViewsAreNotMeasured) {
  TwoPeople scene;
  // The nose scores 0.3 in views 0-2: seen confidently only by views 3 and 4, too few.
  for (int v = 0; v < 3; ++v)
    for (JointCandidate& c : scene.views[v].candidates[unit::kNose]) c.score = 0.3;
  const auto residuals = LeaveOneOutResiduals(scene.cameras, scene.views, scene.people());
  EXPECT_EQ(Total(residuals), 5u * 2u * 24u);
  CalibrationCheckOptions o;
  o.min_score = 0.2;
  EXPECT_EQ(Total(LeaveOneOutResiduals(scene.cameras, scene.views, scene.people(), o)), 5u * 2u * 25u);
}

TEST(UnitLeaveOneOut, NoPeopleNoResiduals) {
  const TwoPeople scene;
  EXPECT_EQ(Total(LeaveOneOutResiduals(scene.cameras, scene.views, {})), 0u);
}

TEST(UnitLeaveOneOut, BadInputIsRejectedWithTheReason) {
  const TwoPeople scene;
  FrameDetections four(scene.views.begin(), scene.views.begin() + 4);
  EXPECT_NE(unit::InvalidArgumentMessage([&] { LeaveOneOutResiduals(scene.cameras, four, scene.people()); })
                .find("4 views for 5 cameras"),
            std::string::npos);
  EXPECT_NE(unit::InvalidArgumentMessage(
                [&] { LeaveOneOutResiduals(scene.cameras, scene.views, scene.people(), {}, {true}); })
                .find("untrusted"),
            std::string::npos);
  CalibrationCheckOptions o;
  o.min_views = 2;
  EXPECT_NE(unit::InvalidArgumentMessage([&] { LeaveOneOutResiduals(scene.cameras, scene.views, {}, o); })
                .find("min_views"),
            std::string::npos);
}

}  // namespace
}  // namespace tcap
