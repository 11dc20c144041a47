#include "fusion/export/bvh_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "common/body_model/builtin_model.h"
#include "common/geometry/rotation.h"
#include "fusion/export/humanoid_joints.h"
#include "fusion/export/person_animation.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap::exporter {
namespace {

using testing_io::ScratchDir;

/// A BVH file read back: the hierarchy in file order and every frame's channel values.
struct ParsedBvh {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<Eigen::Vector3d> offsets;
  std::vector<std::vector<std::string>> channels;
  int end_sites = 0;
  int frames = 0;
  double frame_time = 0.0;
  std::vector<std::vector<double>> values;  // [frame][channel]
};

/// Reads the block of the joint whose name was just read (test input is well formed).
void ParseJoint(std::istringstream& in, int parent, ParsedBvh* bvh) {
  const int self = static_cast<int>(bvh->names.size()) - 1;
  bvh->parents.push_back(parent);
  std::string token;
  in >> token;  // {
  while (in >> token && token != "}") {
    if (token == "OFFSET") {
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      bvh->offsets.push_back(o);
    } else if (token == "CHANNELS") {
      int n = 0;
      in >> n;
      bvh->channels.emplace_back(n);
      for (std::string& c : bvh->channels.back()) in >> c;
    } else if (token == "JOINT") {
      in >> token;
      bvh->names.push_back(token);
      ParseJoint(in, self, bvh);
    } else if (token == "End") {
      in >> token >> token >> token;  // Site { OFFSET
      double ignored;
      in >> ignored >> ignored >> ignored >> token;  // x y z }
      ++bvh->end_sites;
    }
  }
}

ParsedBvh ParseBvh(const std::string& text) {
  std::istringstream in(text);
  ParsedBvh bvh;
  std::string token;
  in >> token >> token;  // HIERARCHY ROOT
  in >> token;
  bvh.names.push_back(token);
  ParseJoint(in, -1, &bvh);
  in >> token >> token >> bvh.frames >> token >> token >> bvh.frame_time;  // MOTION Frames: N Frame Time: t
  size_t channel_count = 0;
  for (const auto& c : bvh.channels) channel_count += c.size();
  bvh.values.assign(bvh.frames, std::vector<double>(channel_count));
  for (auto& frame : bvh.values)
    for (double& v : frame) in >> v;
  return bvh;
}

/// World positions (BVH axes and units) of every joint in `frame`, by the BVH's own
/// forward kinematics: position channels on the root, R = Rz Rx Ry per joint.
std::vector<Eigen::Vector3d> BvhForwardKinematics(const ParsedBvh& bvh, int frame) {
  std::vector<Eigen::Vector3d> positions(bvh.names.size());
  std::vector<Eigen::Matrix3d> rotations(bvh.names.size());
  size_t c = 0;
  const std::vector<double>& v = bvh.values[frame];
  for (size_t j = 0; j < bvh.names.size(); ++j) {
    Eigen::Vector3d position = bvh.offsets[j];
    if (j == 0) position += Eigen::Vector3d(v[0], v[1], v[2]), c = 3;
    const Eigen::Matrix3d local = EulerZxyToMatrix(Eigen::Vector3d(v[c], v[c + 1], v[c + 2]) * M_PI / 180.0);
    c += 3;
    const int p = bvh.parents[j];
    rotations[j] = p < 0 ? local : Eigen::Matrix3d(rotations[p] * local);
    positions[j] = p < 0 ? position : Eigen::Vector3d(positions[p] + rotations[p] * position);
  }
  return positions;
}

AnimatedSkeleton SyntheticAnimation(const ScratchDir& dir, int person) {
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 12, .fps = 25.0});
  return AnimatePerson(BuiltinBodyModel(), ReadPersonTracks(dir.Path("run")).at(person), 25.0);
}

TEST(BvhWriter, WritesTheHumanoidHierarchyWithZxyChannels) {
  ScratchDir dir;
  const ParsedBvh bvh = ParseBvh(BvhText(SyntheticAnimation(dir, 0)));
  ASSERT_EQ(bvh.names.size(), 52u);
  EXPECT_EQ(bvh.names[0], "Hips");
  EXPECT_EQ(bvh.channels[0], (std::vector<std::string>{"Xposition", "Yposition", "Zposition", "Zrotation",
                                                       "Xrotation", "Yrotation"}));
  for (size_t j = 1; j < bvh.channels.size(); ++j)
    EXPECT_EQ(bvh.channels[j], (std::vector<std::string>{"Zrotation", "Xrotation", "Yrotation"})) << bvh.names[j];
  EXPECT_TRUE(bvh.offsets[0].isZero()) << "the root's position is all in its channels";
  EXPECT_EQ(bvh.end_sites, 13);  // head, 2 toes, 10 fingertips
  EXPECT_EQ(bvh.frames, 12);
  EXPECT_NEAR(bvh.frame_time, 0.04, 1e-8);
  // Each joint's parent is its humanoid parent.
  for (size_t j = 1; j < bvh.names.size(); ++j) {
    const HumanoidJoint& h = HumanoidJoints()[HumanoidJointIndex(bvh.names[j])];
    EXPECT_EQ(bvh.names[bvh.parents[j]], HumanoidJoints()[h.parent].name);
  }
}

TEST(BvhWriter, ItsForwardKinematicsGiveTheAnimationsJointsInYUpCentimetres) {
  ScratchDir dir;
  const AnimatedSkeleton animation = SyntheticAnimation(dir, 1);
  const ParsedBvh bvh = ParseBvh(BvhText(animation));
  for (int f = 0; f < bvh.frames; ++f) {
    const std::vector<Eigen::Vector3d> positions = BvhForwardKinematics(bvh, f);
    for (size_t j = 0; j < bvh.names.size(); ++j) {
      const Eigen::Vector3d world = animation.Position(f, HumanoidJointIndex(bvh.names[j]));
      const Eigen::Vector3d expected(100 * world.x(), 100 * world.z(), -100 * world.y());
      EXPECT_LT((positions[j] - expected).norm(), 1e-3) << bvh.names[j] << " frame " << f;  // 6 decimals of cm and deg
    }
  }
}

TEST(BvhWriter, UnitsScaleLengthsNotAngles) {
  ScratchDir dir;
  const AnimatedSkeleton animation = SyntheticAnimation(dir, 0);
  const ParsedBvh cm = ParseBvh(BvhText(animation));
  const ParsedBvh m = ParseBvh(BvhText(animation, {.units_per_metre = 1.0}));
  EXPECT_TRUE(cm.offsets[5].isApprox(100 * m.offsets[5], 1e-5));
  EXPECT_NEAR(cm.values[3][1], 100 * m.values[3][1], 1e-3);
  EXPECT_NEAR(cm.values[3][10], m.values[3][10], 1e-9);
  EXPECT_THROW(BvhText(animation, {.units_per_metre = 0.0}), std::invalid_argument);
}

TEST(BvhWriter, AnglesOfSuccessiveFramesDoNotJumpByATurn) {
  AnimatedSkeleton s;
  s.fps = 10;
  s.joints = {{"Hips", -1, {0, 0, 0}, {0, 0.1, 0}}};
  for (int f = 0; f < 40; ++f) {  // a standing root turns 1.5 times about tcap's up (z)
    SkeletonPose pose;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = AxisAngleToMatrix(Eigen::Vector3d(0, 0, 0.25 * f)) * BvhFromWorld().transpose();
    pose.world_from_joint.push_back(t);
    s.frames.push_back(pose);
  }
  const ParsedBvh bvh = ParseBvh(BvhText(s));
  for (int f = 1; f < bvh.frames; ++f) {
    for (int c = 3; c < 6; ++c) EXPECT_LT(std::abs(bvh.values[f][c] - bvh.values[f - 1][c]), 20.0) << f;
  }
  EXPECT_NEAR(std::abs(bvh.values[39][5]), 0.25 * 39 * 180 / M_PI, 1e-3) << "Y of BVH is tcap's z: the turn is about Y";
}

TEST(BvhWriter, AnUnwritableFileIsAnIoError) {
  ScratchDir dir;
  const AnimatedSkeleton animation = SyntheticAnimation(dir, 0);
  EXPECT_THROW(WriteBvh(dir.Path("no/such/folder/a.bvh"), animation), IoError);
  AnimatedSkeleton empty = animation;
  empty.frames.clear();
  EXPECT_THAT([&] { BvhText(empty); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("person 0: no frames")));
}

}  // namespace
}  // namespace tcap::exporter
