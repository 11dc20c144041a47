#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <thread>
#include <vector>

#include "common/body_model/builtin_model.h"
#include "common/body_model/smplx_layout.h"
#include "fusion/export/humanoid_joints.h"
#include "fusion/export/vmc_frame.h"
#include "fusion/export/vmc_sender.h"
#include "tests/support/unit_test_util.h"
#include "tests/support/vmc_receiver.h"

namespace tcap::exporter {
namespace {

using Clock = std::chrono::steady_clock;

/// A person in a pose that turns every joint: standing at (x, y), facing yaw, arms and
/// fingers bent, jaw open.
FittedPerson PosedPerson(int id, double x, double y, double yaw, double phase) {
  FittedPerson p;
  p.id = id;
  // Standing upright in tcap's z-up world: the model's y (up) to z, then turned by yaw.
  const Eigen::Matrix3d up = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::AngleAxisd global(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * up);
  p.params.pose.col(0) = global.angle() * global.axis();
  for (int j = 1; j < smplx::kJointCount; ++j)
    p.params.pose.col(j) = 0.3 * Eigen::Vector3d(std::sin(j + phase), std::cos(2 * j + phase), std::sin(3 * j));
  p.params.pose.col(smplx::kJaw) = Eigen::Vector3d(0.25, 0, 0);
  p.params.betas(0) = 0.5;
  p.params.expression(1) = 0.7;
  p.params.transl = Eigen::Vector3d(x, y, 1.0);
  p.joints = BuiltinBodyModel().Pose(p.params, false).joints;
  return p;
}

TEST(UnitVmcFrame, UnityNamesEveryHumanoidBoneOnce) {
  const std::vector<std::string>& names = UnityBoneNames();
  ASSERT_EQ(names.size(), HumanoidJoints().size());
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const char* n : {"Hips", "Spine", "Chest", "UpperChest", "Neck", "Head", "LeftShoulder", "LeftUpperArm",
                        "LeftLowerArm", "LeftHand", "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToes",
                        "LeftThumbProximal", "LeftIndexIntermediate", "RightLittleDistal", "RightRingProximal"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

// The bones, chained in Unity's frame from Hips (local position, then local rotation), land
// every joint where the fit put it (in Unity's axes): the axis and handedness conversions
// are consistent, and the receiver's avatar moves as the person did.
TEST(UnitVmcFrame, ChainedBonesReproduceThePosedJoints) {
  const FittedPerson person = PosedPerson(3, 1.0, -2.0, 0.8, 0.0);
  const VmcFrame frame = MakeVmcFrame(BuiltinBodyModel(), person);
  ASSERT_EQ(frame.bones.size(), HumanoidJoints().size());
  const Eigen::Matrix3d to_unity = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, 1, 0, 1, 0).finished();
  std::vector<Eigen::Isometry3d> world(frame.bones.size());
  for (size_t i = 0; i < frame.bones.size(); ++i) {
    const VmcBone& b = frame.bones[i];
    EXPECT_NEAR(b.rotation.norm(), 1.0, 1e-9) << b.name;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translate(b.position).rotate(b.rotation);
    const int parent = HumanoidJoints()[i].parent;
    world[i] = parent < 0 ? local : world[parent] * local;
    const Eigen::Vector3d expected = to_unity * person.joints.col(HumanoidJoints()[i].smplx_joint);
    EXPECT_LT((world[i].translation() - expected).norm(), 1e-6) << b.name;
  }
  // The person stands: Unity's up (y) is their up.
  EXPECT_GT(world[HumanoidJointIndex("Head")].translation().y(), world[0].translation().y() + 0.3);
  EXPECT_NEAR(frame.blends[0].second, 0.25 / kJawFullyOpenRad, 1e-9);
  EXPECT_EQ(frame.blends[0].first, "A");
  EXPECT_DOUBLE_EQ(frame.blends[2].second, 0.7);
}

// Two people streamed at a rig's 30 fps to two receivers on loopback: every frame arrives,
// in order, with the 52 bone names, unit quaternions, at the rate sent and promptly.
TEST(VmcStream, TwoPeopleArriveOnTheirOwnPortsAtTheRigsRate) {
  unit::VmcReceiver receiver(2);
  ASSERT_TRUE(receiver.ok()) << "no two free UDP ports on loopback";
  const int base = receiver.base_port();
  VmcOptions options;
  options.port = base;
  options.max_people = 2;
  VmcSender sender(options);
  constexpr int kFrames = 30;
  constexpr double kFps = 30.0;
  std::vector<Clock::time_point> sent;
  for (int f = 0; f < kFrames; ++f) {
    const std::vector<FittedPerson> people = {PosedPerson(7, 0, 0, 0.1 * f, 0.05 * f),
                                              PosedPerson(2, 1, 1, -0.1 * f, 0.1 * f),
                                              PosedPerson(9, 2, 2, 0.0, 0.0)};  // a third: no port left
    sent.push_back(Clock::now());
    EXPECT_EQ(sender.Send(BuiltinBodyModel(), people, f / kFps), 2);
    std::this_thread::sleep_until(sent.front() + std::chrono::microseconds(static_cast<int>(1e6 * (f + 1) / kFps)));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  receiver.Stop();
  EXPECT_EQ(sender.PortOf(7), base);
  EXPECT_EQ(sender.PortOf(2), base + 1);
  EXPECT_EQ(sender.PortOf(9), -1);
  EXPECT_EQ(sender.skipped(), kFrames);
  EXPECT_EQ(sender.sent(), 2 * kFrames);
  EXPECT_EQ(receiver.Bones(), std::set<std::string>(UnityBoneNames().begin(), UnityBoneNames().end()));
  EXPECT_EQ(receiver.BoneMessages(), 2 * kFrames * static_cast<int>(UnityBoneNames().size()));
  EXPECT_LT(receiver.WorstQuaternionError(), 1e-5);
  for (int port = base; port < base + 2; ++port) {
    const auto arrivals = receiver.Arrivals(port);
    ASSERT_EQ(static_cast<int>(arrivals.size()), kFrames) << "port " << port;
    const std::vector<double> times = receiver.Times(port);
    EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
    std::vector<double> latency_ms;
    for (int f = 0; f < kFrames; ++f)
      latency_ms.push_back(std::chrono::duration<double, std::milli>(arrivals[f] - sent[f]).count());
    std::sort(latency_ms.begin(), latency_ms.end());
    const double rate = (kFrames - 1) / std::chrono::duration<double>(arrivals.back() - arrivals.front()).count();
    std::printf("port %d: %d bundles at %.1f Hz (sent at %.0f), latency median %.2f ms, max %.2f ms\n", port,
                kFrames, rate, kFps, latency_ms[kFrames / 2], latency_ms.back());
    // Generous bounds: they fail only when frames are batched or held back, not on a busy machine.
    EXPECT_GT(rate, 0.5 * kFps);
    EXPECT_LT(latency_ms[kFrames / 2], 250.0);
  }
}

TEST(UnitVmcSender, BadAddressesNameTheForm) {
  EXPECT_EQ(ParseVmcAddress("10.0.0.5:39540").port, 39540);
  EXPECT_EQ(ParseVmcAddress("10.0.0.5:39540").host, "10.0.0.5");
  for (const char* text : {"39539", "host:", "host:99999", ":39539"}) {
    const std::string message = unit::InvalidArgumentMessage([&] { ParseVmcAddress(text); });
    EXPECT_FALSE(message.empty()) << text;
  }
  EXPECT_NE(unit::InvalidArgumentMessage([] { ParseVmcAddress("host"); }).find("HOST:PORT"), std::string::npos);
}

}  // namespace
}  // namespace tcap::exporter
