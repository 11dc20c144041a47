// Conversions reject inconsistent data instead of crashing on it.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "common/dds/convert.h"
#include "common/skeleton/layout.h"

namespace tcap::dds {
namespace {

DetectionsMessage TwoCandidateMessage() {
  const SkeletonLayout& layout = Body25Layout();
  DetectionsMessage m;
  m.header = Header{0, 1, 0, 0, "edge-0"};
  m.view = ViewDetections::Empty(layout.joint_count(), layout.limb_count());
  for (auto& joint : m.view.candidates) joint.push_back(JointCandidate{Eigen::Vector2d(10, 20), 0.5, {}});
  for (auto& paf : m.view.pafs) paf = Eigen::MatrixXd::Constant(1, 1, 0.25);
  return m;
}

TEST(DdsConvertTest, ValidMessageRoundTripsThroughTheWireStruct) {
  const DetectionsMessage m = TwoCandidateMessage();
  const Owned<tcap_BodyDetections> wire = ToWire(m);
  const DetectionsMessage back = FromWire(*wire);
  EXPECT_EQ(back.header, m.header);
  EXPECT_EQ(back.view.candidates.size(), m.view.candidates.size());
  EXPECT_TRUE(back.view.tau_person_ids.empty());
  for (const auto& joint : back.view.candidates)
    for (const JointCandidate& c : joint) EXPECT_TRUE(c.tau.empty());
}

TEST(DdsConvertTest, InconsistentDetectionsAreMalformed) {
  DetectionsMessage bad_paf = TwoCandidateMessage();
  bad_paf.view.pafs[3] = Eigen::MatrixXd::Zero(2, 1);  // joint A has one candidate
  EXPECT_THROW(ToWire(bad_paf), MalformedSample);

  DetectionsMessage bad_layout = TwoCandidateMessage();
  bad_layout.layout = "NOPE";
  EXPECT_THROW(ToWire(bad_layout), MalformedSample);

  DetectionsMessage bad_tau = TwoCandidateMessage();
  bad_tau.view.tau_person_ids = {1, 2};
  bad_tau.view.candidates[4][0].tau = {0.5f};  // one value for two persons
  EXPECT_THROW(ToWire(bad_tau), MalformedSample);

  DetectionsMessage nan = TwoCandidateMessage();
  nan.view.candidates[4][0].score = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ToWire(nan), MalformedSample);

  // A received sample whose PAF value count disagrees with rows x cols.
  Owned<tcap_BodyDetections> wire = ToWire(TwoCandidateMessage());
  wire->pafs._buffer[0].cols = 5;
  try {
    FromWire(*wire);
    ADD_FAILURE() << "expected MalformedSample";
  } catch (const MalformedSample& e) {
    EXPECT_NE(std::string(e.what()).find("paf 0"), std::string::npos) << e.what();
  }
  // And one with a joint list of the wrong length.
  Owned<tcap_BodyDetections> short_joints = ToWire(TwoCandidateMessage());
  short_joints->joints._length = 3;  // Owned frees by _maximum, so no leak
  EXPECT_THROW(FromWire(*short_joints), MalformedSample);
}

// A sample off the wire gets the recordings' value check (DetectionsValueError): a forged
// negative score or PAF, or a prior outside [0, 1], is refused naming the value, not only
// NaN and inf.
TEST(DdsConvertTest, ReceivedValuesOutsideTheirRangesAreMalformed) {
  const auto refused = [](const std::function<void(tcap_BodyDetections&)>& forge, const std::string& expected) {
    DetectionsMessage m = TwoCandidateMessage();
    m.view.tau_person_ids = {1};
    for (auto& joint : m.view.candidates) joint[0].tau = {0.5f};
    Owned<tcap_BodyDetections> wire = ToWire(m);
    forge(*wire);
    try {
      FromWire(*wire);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const MalformedSample& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused([](auto& w) { w.joints._buffer[2].candidates._buffer[0].score = -0.25f; }, "score -0.25, outside [0, 10]");
  refused([](auto& w) { w.pafs._buffer[7].values._buffer[0] = -0.5f; }, "entry (0, 0) is -0.5, outside [0, 10]");
  refused([](auto& w) { w.pafs._buffer[7].values._buffer[0] = 11.0f; }, "is 11, outside [0, 10]");
  refused([](auto& w) { w.joints._buffer[4].candidates._buffer[0].tau._buffer[0] = 1.5f; }, "tau 1.5, outside [0, 1]");
  refused([](auto& w) { w.joints._buffer[4].candidates._buffer[0].x = std::numeric_limits<float>::infinity(); },
          "not finite");
}

TEST(DdsConvertTest, LongIdsAreRefusedNotTruncated) {
  DetectionsMessage m = TwoCandidateMessage();
  m.header.node_id = std::string(64, 'x');
  EXPECT_THROW(ToWire(m), std::invalid_argument);
  m.header.node_id = std::string(63, 'x');
  EXPECT_EQ(FromWire(*ToWire(m)).header.node_id, m.header.node_id);
}

TEST(DdsConvertTest, InvalidCalibrationIsMalformed) {
  Eigen::Matrix3d K;
  K << 1000, 0, 320, 0, 1000, 240, 0, 0, 1;
  const Camera cam("c0", K, Eigen::Matrix<double, 3, 4>::Identity(), 640, 480);
  Owned<tcap_CameraCalibration> wire = ToWire(cam, Header{3, 0, 0, 0, "config"});
  wire->width = 0;
  try {
    FromWire(*wire);
    ADD_FAILURE() << "expected MalformedSample";
  } catch (const MalformedSample& e) {
    EXPECT_NE(std::string(e.what()).find("camera 3"), std::string::npos) << e.what();
  }
}

TEST(DdsConvertTest, SkeletonsWithWrongJointCountAreMalformed) {
  SkeletonsMessage m;
  Skeleton3D s;
  s.id = 1;
  s.joints = Eigen::Matrix4Xd::Zero(4, 24);  // BODY25 has 25
  m.persons.push_back(s);
  EXPECT_THROW(FromWire(*ToWire(m)), MalformedSample);
}

}  // namespace
}  // namespace tcap::dds
