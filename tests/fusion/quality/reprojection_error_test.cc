// Reprojection part of the quality report: known pixel offsets per camera come back as the
// reported errors; far candidates are not matched; close people do not share a candidate.
#include "fusion/quality/reprojection_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/skeleton/body25.h"

#include "fusion/quality/quality_report.h"
#include "tests/fusion/quality/quality_test_util.h"

namespace tcap::quality {
namespace {

using testing::ProjectedDetections;
using testing::Rig3;
using testing::StandingPerson;

QualityInputs OnePersonRun(const std::vector<Eigen::Vector2d>& offsets, int frames = 3) {
  QualityInputs in;
  in.cameras = Rig3();
  in.layout = Body25Layout();
  for (int f = 0; f < frames; ++f) {
    QualityFrame frame;
    frame.frame_id = f;
    frame.people = {StandingPerson(7, 0.1 * f, 0.0)};
    frame.views = ProjectedDetections(in.cameras, in.layout, frame.people, offsets);
    in.frames.push_back(frame);
  }
  return in;
}

TEST(QualityReprojection, ReportsEachCamerasPixelOffset) {
  // 3-4-5 triangles: offsets of 2.5, 5 and 7.5 px in different directions.
  const std::vector<Eigen::Vector2d> offsets = {{1.5, 2.0}, {-4.0, 3.0}, {4.5, -6.0}};
  const QualityReport r = ComputeQualityReport(OnePersonRun(offsets));
  ASSERT_EQ(r.reprojection.cameras.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    const ErrorStats& s = r.reprojection.cameras[c].all;
    EXPECT_NEAR(s.median_px, offsets[c].norm(), 1e-9) << "camera " << c;
    EXPECT_NEAR(s.p90_px, offsets[c].norm(), 1e-9);
    EXPECT_GT(s.projected, 60u);  // 25 joints x 3 frames, all inside these images
    EXPECT_EQ(s.matched, s.projected);
    EXPECT_DOUBLE_EQ(s.match_rate(), 1.0);
    EXPECT_NEAR(r.reprojection.cameras[c].joints[body25::kNose].median_px, offsets[c].norm(), 1e-9);
  }
  EXPECT_NEAR(r.reprojection.all.median_px, 5.0, 1e-9);
  EXPECT_NEAR(r.reprojection.joints[body25::kLWrist].median_px, 5.0, 1e-9);
  EXPECT_EQ(r.reprojection.joints[body25::kLWrist].matched, 9u);  // 3 cameras x 3 frames
}

TEST(QualityReprojection, FarCandidateIsNotMatchedAndNearestWins) {
  QualityInputs in = OnePersonRun({{0, 0}, {0, 0}, {0, 0}}, 1);
  ViewDetections& view = in.frames[0].views[1];
  // Nose: the right candidate replaced by one 200 px away (beyond any gate of this size).
  view.candidates[body25::kNose][0].pixel += Eigen::Vector2d(200.0, 0.0);
  // Neck: a second candidate 3 px off; the exact one stays the nearest.
  view.candidates[body25::kNeck].push_back({view.candidates[body25::kNeck][0].pixel + Eigen::Vector2d(0, 3), 1.0, {}});
  testing::ShapePafs(in.layout, &view);
  const QualityReport r = ComputeQualityReport(in);
  const ErrorStats& nose = r.reprojection.cameras[1].joints[body25::kNose];
  EXPECT_EQ(nose.projected, 1u);
  EXPECT_EQ(nose.matched, 0u);
  EXPECT_TRUE(std::isnan(nose.median_px));
  EXPECT_DOUBLE_EQ(nose.match_rate(), 0.0);
  EXPECT_NEAR(r.reprojection.cameras[1].joints[body25::kNeck].median_px, 0.0, 1e-9);
  EXPECT_EQ(r.reprojection.cameras[1].all.matched, r.reprojection.cameras[1].all.projected - 1);
}

TEST(QualityReprojection, CloseNeighbourCannotStealTheCandidate) {
  QualityInputs in;
  in.cameras = Rig3();
  in.layout = Body25Layout();
  QualityFrame frame;
  frame.people = {StandingPerson(1, 0.0, 0.0), StandingPerson(2, 0.0, 0.1)};
  frame.views = ProjectedDetections(in.cameras, in.layout, frame.people, {{0, 0}, {0, 0}, {0, 0}});
  // Camera 0, nose: only person 1's candidate is left; person 2 projects within its gate.
  ViewDetections& view = frame.views[0];
  Eigen::Vector2d nose1, nose2;
  ASSERT_TRUE(in.cameras[0].Project(frame.people[0].joints.col(body25::kNose).head<3>(), &nose1));
  ASSERT_TRUE(in.cameras[0].Project(frame.people[1].joints.col(body25::kNose).head<3>(), &nose2));
  ASSERT_GT((nose1 - nose2).norm(), 5.0);
  ASSERT_LT((nose1 - nose2).norm(), 0.1 * 300.0);  // well inside a 10 % gate of a ~400 px person
  view.candidates[body25::kNose] = {{nose1, 1.0, {}}};
  testing::ShapePafs(in.layout, &view);
  in.frames.push_back(frame);
  const QualityReport r = ComputeQualityReport(in);
  const ErrorStats& s = r.reprojection.cameras[0].joints[body25::kNose];
  EXPECT_EQ(s.projected, 2u);
  EXPECT_EQ(s.matched, 1u);
  EXPECT_NEAR(s.median_px, 0.0, 1e-9);
}

TEST(QualityReprojection, GateScalesWithPersonSizeAboveAFloor) {
  QualityOptions o;
  o.gate_fraction = 0.1;
  o.gate_min_px = 10.0;
  EXPECT_DOUBLE_EQ(MatchGatePx({{0, 0}, {300, 400}}, o), 50.0);
  EXPECT_DOUBLE_EQ(MatchGatePx({{0, 0}, {30, 40}}, o), 10.0);
  EXPECT_DOUBLE_EQ(MatchGatePx({{5, 5}}, o), 10.0);
}

TEST(QualityReprojection, JointsOutsideTheImageOrUnestimatedAreNotCounted) {
  QualityInputs in = OnePersonRun({{0, 0}, {0, 0}, {0, 0}}, 1);
  in.frames[0].people[0].joints(3, body25::kRWrist) = 0.0;
  const QualityReport r = ComputeQualityReport(in);
  for (const CameraReprojection& c : r.reprojection.cameras) EXPECT_EQ(c.joints[body25::kRWrist].projected, 0u);
  EXPECT_EQ(r.reprojection.all.projected, 3u * 24u);
}

}  // namespace
}  // namespace tcap::quality
