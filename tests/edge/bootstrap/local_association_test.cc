// The edge's local association: known answers on a hand-made camera, two people competing
// for one candidate, a candidate too far, joints without confidence or behind the camera.
#include "edge/bootstrap/local_association.h"

#include <gtest/gtest.h>

#include "tests/support/front_camera.h"

#include <stdexcept>

namespace tcap {
namespace {


// A skeleton of 25 joints with no confidence, but joint `joint` at `at` (confidence 1).
Skeleton3D OneJoint(int id, int joint, const Eigen::Vector3d& at) {
  Skeleton3D s;
  s.id = id;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  s.joints.col(joint) << at, 1.0;
  return s;
}

// A candidate at pixel (x, y) with a detector score.
JointCandidate At(double x, double y, double score) {
  JointCandidate c;
  c.pixel = {x, y};
  c.score = score;
  return c;
}

ViewDetections Candidates(int joint, const std::vector<JointCandidate>& candidates) {
  ViewDetections d = ViewDetections::Empty(25, 0);
  d.candidates[joint] = candidates;
  return d;
}

TEST(AssociateInView, TakesTheNearestCandidateWithinReach) {
  // Wrist (joint 4) at (0.1, 0, 2) projects to (550, 400).
  auto people = AssociateInView(testing::FrontCamera(), {OneJoint(7, 4, {0.1, 0, 2})},
                                      Candidates(4, {At(560, 400, 0.6), At(552, 401, 0.9), At(700, 400, 0.8)}));
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].id, 7);
  EXPECT_EQ(people[0].joints.cols(), 25);
  ASSERT_EQ(people[0].associated.cols(), 25);
  EXPECT_DOUBLE_EQ(people[0].associated(0, 4), 552);
  EXPECT_DOUBLE_EQ(people[0].associated(1, 4), 401);
  EXPECT_DOUBLE_EQ(people[0].associated(2, 4), 0.9);
  // Every other joint: no confidence, so not associated.
  people[0].associated.col(4).setZero();
  EXPECT_EQ(people[0].associated.cwiseAbs().maxCoeff(), 0.0);
}

TEST(AssociateInView, TwoPeopleCompetingForOneCandidateTheNearerWins) {
  // Person 1's wrist projects to (550, 400), person 2's to (560, 400); one candidate at
  // (558, 400): person 2 is nearer (2 px against 8 px) and takes it.
  const std::vector<Skeleton3D> skeletons = {OneJoint(1, 4, {0.1, 0, 2}), OneJoint(2, 4, {0.12, 0, 2})};
  auto people = AssociateInView(testing::FrontCamera(), skeletons, Candidates(4, {At(558, 400, 0.7)}));
  ASSERT_EQ(people.size(), 2u);
  EXPECT_EQ(people[0].id, 1);
  EXPECT_EQ(people[0].associated(2, 4), 0.0);
  EXPECT_DOUBLE_EQ(people[1].associated(0, 4), 558);
  EXPECT_DOUBLE_EQ(people[1].associated(2, 4), 0.7);

  // With a second candidate near person 1, each gets one (one to one).
  people = AssociateInView(testing::FrontCamera(), skeletons, Candidates(4, {At(558, 400, 0.7), At(549, 400, 0.5)}));
  EXPECT_DOUBLE_EQ(people[0].associated(0, 4), 549);
  EXPECT_DOUBLE_EQ(people[1].associated(0, 4), 558);

  // Person 1's only candidate within reach (558, 8 px off; 590 is 40 px off) goes to the
  // nearer person 2, so person 1 stays unassociated rather than sharing it.
  people = AssociateInView(testing::FrontCamera(), skeletons, Candidates(4, {At(558, 400, 0.7), At(590, 400, 0.5)}));
  EXPECT_EQ(people[0].associated(2, 4), 0.0);
  EXPECT_DOUBLE_EQ(people[1].associated(0, 4), 558);
}

TEST(AssociateInView, ACandidateTooFarIsNotAssociated) {
  const std::vector<Skeleton3D> skeletons = {OneJoint(3, 0, {0, 0, 2})};  // nose at (500, 400)
  EXPECT_EQ(AssociateInView(testing::FrontCamera(), skeletons, Candidates(0, {At(530, 400, 0.9)}))[0].associated(2, 0), 0.0);
  // The same candidate with a larger reach.
  const auto wider = AssociateInView(testing::FrontCamera(), skeletons, Candidates(0, {At(530, 400, 0.9)}), 40.0);
  EXPECT_DOUBLE_EQ(wider[0].associated(0, 0), 530);
}

TEST(AssociateInView, SkipsUnknownJointsAndJointsBehindTheCamera) {
  Skeleton3D behind = OneJoint(5, 4, {0, 0, -2});  // projects through the centre if not checked
  Skeleton3D unknown = OneJoint(6, 3, {0, 0, 2});
  unknown.joints(3, 3) = 0;  // no confidence
  ViewDetections d = Candidates(4, {At(500, 400, 0.9)});
  d.candidates[3] = {At(500, 400, 0.9)};
  const auto people = AssociateInView(testing::FrontCamera(), {behind, unknown}, d);
  EXPECT_EQ(people[0].associated.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(people[1].associated.cwiseAbs().maxCoeff(), 0.0);
}

TEST(AssociateInView, EmptyInputsAndInvalidArguments) {
  EXPECT_TRUE(AssociateInView(testing::FrontCamera(), {}, ViewDetections::Empty(25, 0)).empty());
  // Detections without candidate lists: the person comes back unassociated.
  const auto people = AssociateInView(testing::FrontCamera(), {OneJoint(1, 4, {0.1, 0, 2})}, ViewDetections{});
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].associated.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(AssociateInView(testing::FrontCamera(), {OneJoint(1, 4, {0.1, 0, 2})}, ViewDetections{}, 0.0),
               std::invalid_argument);
  Skeleton3D short_one;
  short_one.joints = Eigen::Matrix4Xd::Zero(4, 15);
  EXPECT_THROW(AssociateInView(testing::FrontCamera(), {OneJoint(1, 4, {0.1, 0, 2}), short_one}, ViewDetections{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tcap
