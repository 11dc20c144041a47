// The edge node's part stage without DDS: part mode names, which skeletons each mode
// bootstraps a frame with, and the node refusing a part mode without a part source.
// (In tests/orchestration because tcap_edge_node is linked here, not in tests/edge.)
#include "edge/node/edge_parts.h"

#include <gtest/gtest.h>

#include "tests/support/front_camera.h"

#include <stdexcept>

#include "edge/node/edge_node.h"

namespace tcap {
namespace {


// One person whose right wrist (joint 4) is at (x, 0, 2); the detections of that frame
// have a right-wrist candidate exactly where it projects.
Skeleton3D Wrist(double x) {
  Skeleton3D s;
  s.id = 3;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  s.joints.col(4) << x, 0, 2, 1;
  return s;
}
ViewDetections WristDetections(double x) {
  ViewDetections d = ViewDetections::Empty(25, 0);
  JointCandidate wrist;
  wrist.pixel = {500 + 500 * x, 400};
  wrist.score = 0.9;
  d.candidates[4] = {wrist};
  return d;
}

TEST(EdgeParts, ModeNamesRoundTrip) {
  for (PartMode m : {PartMode::kOff, PartMode::kSynchronous, PartMode::kPipelined})
    EXPECT_EQ(ParsePartMode(PartModeName(m)), m);
  EXPECT_EQ(PartModeName(PartMode::kSynchronous), "sync");
  EXPECT_FALSE(ParsePartMode("synchronous").has_value());
}

TEST(EdgeParts, SynchronousUsesTheFramesOwnSkeletons) {
  const DetectionHistory detections =
      DetectionHistoryOf({WristDetections(0.0), WristDetections(0.1), WristDetections(0.2)});
  SkeletonHistory history = {{0, {Wrist(0.0)}}, {1, {Wrist(0.1)}}};
  EXPECT_FALSE(EdgePeopleForFrame(PartMode::kSynchronous, testing::FrontCamera(), 2, history, detections, 25).has_value());
  EXPECT_FALSE(EdgePeopleForFrame(PartMode::kOff, testing::FrontCamera(), 1, history, detections, 25).has_value());
  const auto people = EdgePeopleForFrame(PartMode::kSynchronous, testing::FrontCamera(), 1, history, detections, 25);
  ASSERT_TRUE(people.has_value());
  ASSERT_EQ(people->size(), 1u);
  EXPECT_DOUBLE_EQ((*people)[0].joints(0, 4), 0.1);
  EXPECT_DOUBLE_EQ((*people)[0].associated(0, 4), 550);
  // A frame without detections counts as missing.
  history[7] = {Wrist(0.0)};
  EXPECT_FALSE(EdgePeopleForFrame(PartMode::kSynchronous, testing::FrontCamera(), 7, history, detections, 25).has_value());
}

TEST(EdgeParts, PipelinedMovesTheLastFrameForward) {
  const DetectionHistory detections =
      DetectionHistoryOf({WristDetections(0.0), WristDetections(0.1), WristDetections(0.2)});
  // Only frame 1's skeletons: frame 2 gets them unmoved, with frame 1's association.
  SkeletonHistory history = {{1, {Wrist(0.1)}}};
  auto people = EdgePeopleForFrame(PartMode::kPipelined, testing::FrontCamera(), 2, history, detections, 25);
  ASSERT_TRUE(people.has_value());
  EXPECT_DOUBLE_EQ((*people)[0].joints(0, 4), 0.1);
  EXPECT_DOUBLE_EQ((*people)[0].associated(0, 4), 550);
  // With frame 0 too: constant velocity, 0.1 m per frame.
  history[0] = {Wrist(0.0)};
  people = EdgePeopleForFrame(PartMode::kPipelined, testing::FrontCamera(), 2, history, detections, 25);
  ASSERT_TRUE(people.has_value());
  EXPECT_NEAR((*people)[0].joints(0, 4), 0.2, 1e-12);
  // Frame 1 missing: nothing to bootstrap frame 2 with.
  history.erase(1);
  EXPECT_FALSE(EdgePeopleForFrame(PartMode::kPipelined, testing::FrontCamera(), 2, history, detections, 25).has_value());
}

TEST(EdgeParts, ANodeWithAPartModeNeedsAPartSource) {
  EdgeNodeOptions options;
  options.parts = PartMode::kSynchronous;
  EXPECT_THROW(EdgeNode(options, testing::FrontCamera(), {}), std::invalid_argument);
  options.parts = PartMode::kOff;
  EXPECT_NO_THROW(EdgeNode(options, testing::FrontCamera(), {}));
  options.skeleton_deadline_ms = -1;
  EXPECT_THROW(EdgeNode(options, testing::FrontCamera(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
