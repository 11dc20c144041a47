#include "common/skeleton/layout.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tcap {
namespace {

using ::testing::HasSubstr;

TEST(LayoutTest, Body25JointsInOpenPoseOrder) {
  const SkeletonLayout& l = Body25Layout();
  EXPECT_EQ(l.name, "BODY25");
  ASSERT_EQ(l.joint_count(), 25);
  EXPECT_EQ(l.parents.size(), 25u);
  // FORMAT.md 1.1.
  const std::vector<std::string> expected = {
      "Nose",   "Neck",   "RShoulder", "RElbow", "RWrist",  "LShoulder", "LElbow", "LWrist",    "MidHip",
      "RHip",   "RKnee",  "RAnkle",    "LHip",   "LKnee",   "LAnkle",    "REye",   "LEye",      "REar",
      "LEar",   "LBigToe", "LSmallToe", "LHeel", "RBigToe", "RSmallToe", "RHeel"};
  EXPECT_EQ(l.joint_names, expected);
  EXPECT_EQ(l.joint_names[0], "Nose");
  EXPECT_EQ(l.joint_names[1], "Neck");
  EXPECT_EQ(l.joint_names[8], "MidHip");
  EXPECT_EQ(l.joint_names[11], "RAnkle");
  EXPECT_EQ(l.joint_names[14], "LAnkle");
  EXPECT_EQ(l.joint_names[24], "RHeel");
  EXPECT_EQ(l.JointIndex("Neck"), 1);
  EXPECT_EQ(l.JointIndex("LWrist"), 7);
  EXPECT_EQ(l.JointIndex("LBigToe"), 19);
  EXPECT_EQ(l.JointIndex("Pelvis"), -1);
  EXPECT_EQ(l.root, 1);
  EXPECT_NO_THROW(l.Validate());
}

TEST(LayoutTest, Body25LimbsInPafFileOrder) {
  const SkeletonLayout& l = Body25Layout();
  // FORMAT.md 1.1, PAF k = (A, B), A = row side, B = column side.
  const std::vector<std::pair<int, int>> expected = {
      {1, 8},   {9, 10},  {10, 11}, {8, 9},   {8, 12},  {12, 13}, {13, 14}, {1, 2},  {2, 3},
      {3, 4},   {2, 17},  {1, 5},   {5, 6},   {6, 7},   {5, 18},  {1, 0},   {0, 15}, {0, 16},
      {15, 17}, {16, 18}, {14, 19}, {19, 20}, {14, 21}, {11, 22}, {22, 23}, {11, 24}};
  ASSERT_EQ(l.limb_count(), 26);
  for (int k = 0; k < 26; ++k) {
    EXPECT_EQ(l.limbs[k].first, expected[k].first) << "PAF " << k;
    EXPECT_EQ(l.limbs[k].second, expected[k].second) << "PAF " << k;
  }
  // Spot checks by name against the table's labels.
  auto named = [&](int k) { return l.joint_names[l.limbs[k].first] + "-" + l.joint_names[l.limbs[k].second]; };
  EXPECT_EQ(named(0), "Neck-MidHip");
  EXPECT_EQ(named(10), "RShoulder-REar");
  EXPECT_EQ(named(14), "LShoulder-LEar");
  EXPECT_EQ(named(15), "Neck-Nose");
  EXPECT_EQ(named(21), "LBigToe-LSmallToe");
  EXPECT_EQ(named(25), "RAnkle-RHeel");
}

TEST(LayoutTest, Body25KinematicTree) {
  const SkeletonLayout& l = Body25Layout();
  EXPECT_EQ(l.parents[8], -1);  // MidHip is the kinematic root
  EXPECT_EQ(l.parents[1], 8);   // Neck -> MidHip
  EXPECT_EQ(l.parents[4], 3);   // RWrist -> RElbow
  EXPECT_EQ(l.parents[20], 19); // LSmallToe -> LBigToe
  EXPECT_EQ(l.parents[24], 11); // RHeel -> RAnkle
}

TEST(LayoutTest, Coco17Layout) {
  const SkeletonLayout& l = Coco17Layout();
  EXPECT_EQ(l.name, "COCO17");
  ASSERT_EQ(l.joint_count(), 17);
  EXPECT_EQ(l.parents.size(), 17u);
  EXPECT_EQ(l.limb_count(), 19);
  EXPECT_EQ(l.joint_names[0], "Nose");
  EXPECT_EQ(l.joint_names[5], "LShoulder");
  EXPECT_EQ(l.joint_names[6], "RShoulder");
  EXPECT_EQ(l.joint_names[11], "LHip");
  EXPECT_EQ(l.joint_names[16], "RAnkle");
  EXPECT_EQ(l.limbs[0], std::make_pair(15, 13));  // LAnkle-LKnee, COCO's first skeleton edge
  EXPECT_EQ(l.limbs[18], std::make_pair(4, 6));   // REar-RShoulder, its last
  EXPECT_NO_THROW(l.Validate());
}

TEST(LayoutTest, Shelf15Layout) {
  const SkeletonLayout& l = Shelf15Layout();
  EXPECT_EQ(l.name, "SHELF15");
  ASSERT_EQ(l.joint_count(), 15);
  EXPECT_EQ(l.parents.size(), 15u);
  // FORMAT.md 5.
  EXPECT_EQ(l.joint_names[0], "RAnkle");
  EXPECT_EQ(l.joint_names[2], "RHip");
  EXPECT_EQ(l.joint_names[3], "LHip");
  EXPECT_EQ(l.joint_names[6], "RWrist");
  EXPECT_EQ(l.joint_names[9], "LShoulder");
  EXPECT_EQ(l.joint_names[12], "BottomHead");
  EXPECT_EQ(l.joint_names[13], "TopHead");
  EXPECT_EQ(l.joint_names[14], "Pelvis");
  EXPECT_EQ(l.root, 14);
  EXPECT_EQ(l.parents[14], -1);
  EXPECT_NO_THROW(l.Validate());
}

TEST(LayoutTest, LayoutsAreSingletons) {
  EXPECT_EQ(&Body25Layout(), &Body25Layout());
  EXPECT_EQ(&Coco17Layout(), &Coco17Layout());
}

TEST(LayoutTest, FindLayout) {
  EXPECT_EQ(FindLayout("body_25"), &Body25Layout());
  EXPECT_EQ(FindLayout("BODY25"), &Body25Layout());
  EXPECT_EQ(FindLayout("Body-25"), &Body25Layout());
  EXPECT_EQ(FindLayout("coco"), &Coco17Layout());
  EXPECT_EQ(FindLayout("COCO17"), &Coco17Layout());
  EXPECT_EQ(FindLayout("coco_17"), &Coco17Layout());
  EXPECT_EQ(FindLayout("shelf15"), &Shelf15Layout());
  EXPECT_EQ(FindLayout("SHELF"), &Shelf15Layout());
  EXPECT_EQ(FindLayout("body_26"), nullptr);
  EXPECT_EQ(FindLayout("mpii"), nullptr);
  EXPECT_EQ(FindLayout(""), nullptr);
}

// A valid 5-joint chain: 0 - 1 - 2 - 3 - 4, root 0, limbs along the chain.
SkeletonLayout SmallLayout() {
  SkeletonLayout l;
  l.name = "small";
  l.joint_names = {"a", "b", "c", "d", "e"};
  l.parents = {-1, 0, 1, 2, 3};
  l.limbs = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  l.root = 0;
  return l;
}

std::string ValidateMessage(const SkeletonLayout& l) {
  try {
    l.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LayoutTest, ValidateAcceptsSmallLayout) { EXPECT_NO_THROW(SmallLayout().Validate()); }

TEST(LayoutTest, ValidateRejectsCycleInParents) {
  SkeletonLayout l = SmallLayout();
  l.parents = {-1, 0, 4, 2, 3};  // 2 -> 4 -> 3 -> 2, one root
  EXPECT_THAT(ValidateMessage(l), HasSubstr("cycle"));
  l.parents = {-1, 2, 1, 2, 3};  // 1 <-> 2
  EXPECT_THAT(ValidateMessage(l), HasSubstr("cycle"));
  l.parents = {-1, 0, 1, 2, 4};  // self parent
  EXPECT_THROW(l.Validate(), std::invalid_argument);
  l.parents = {1, 2, 3, 4, 0};  // a cycle through every joint, no root
  EXPECT_THROW(l.Validate(), std::invalid_argument);
}

TEST(LayoutTest, ValidateRejectsTwoRoots) {
  SkeletonLayout l = SmallLayout();
  l.parents = {-1, 0, -1, 2, 3};
  EXPECT_THAT(ValidateMessage(l), HasSubstr("root"));
  EXPECT_THAT(ValidateMessage(l), HasSubstr("small"));
}

TEST(LayoutTest, ValidateRejectsOutOfRangeParentAndRoot) {
  SkeletonLayout l = SmallLayout();
  l.parents = {-1, 0, 1, 5, 3};
  EXPECT_THROW(l.Validate(), std::invalid_argument);
  l.parents = {-1, 0, 1, -2, 3};
  EXPECT_THROW(l.Validate(), std::invalid_argument);
  l = SmallLayout();
  l.root = 5;
  EXPECT_THROW(l.Validate(), std::invalid_argument);
  l.root = -1;
  EXPECT_THROW(l.Validate(), std::invalid_argument);
}

TEST(LayoutTest, ValidateRejectsOutOfRangeLimb) {
  SkeletonLayout l = SmallLayout();
  l.limbs.push_back({2, 5});
  EXPECT_THAT(ValidateMessage(l), HasSubstr("limb"));
  l = SmallLayout();
  l.limbs.push_back({-1, 0});
  EXPECT_THAT(ValidateMessage(l), HasSubstr("limb"));
  l = SmallLayout();
  l.limbs.push_back({3, 3});
  EXPECT_THAT(ValidateMessage(l), HasSubstr("limb"));
}

TEST(LayoutTest, ValidateRejectsDisconnectedLimbGraph) {
  SkeletonLayout l = SmallLayout();
  l.limbs = {{0, 1}, {1, 2}, {3, 4}};  // {3, 4} unreachable from the root
  EXPECT_THAT(ValidateMessage(l), HasSubstr("limb graph"));
  l.limbs = {{0, 1}, {1, 2}, {2, 3}};  // joint 4 in no limb
  EXPECT_THAT(ValidateMessage(l), HasSubstr("limb graph"));
  // Reachability ignores limb direction.
  l.limbs = {{1, 0}, {2, 1}, {3, 2}, {4, 3}};
  EXPECT_NO_THROW(l.Validate());
}

TEST(LayoutTest, ValidateRejectsSizeMismatch) {
  SkeletonLayout l = SmallLayout();
  l.parents.pop_back();
  EXPECT_THAT(ValidateMessage(l), HasSubstr("parents"));
  l = SmallLayout();
  l.parents.push_back(0);
  EXPECT_THAT(ValidateMessage(l), HasSubstr("parents"));
  l = SmallLayout();
  l.joint_names.clear();
  l.parents.clear();
  l.limbs.clear();
  EXPECT_THROW(l.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
