#include "calibration/extrinsics/extrinsics_from_people.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration/extrinsics/rig_comparison.h"
#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

/// Two people walking circles in a rig, every camera seeing both exactly (PAFs join each
/// person's own joints only), as streams.
std::vector<std::vector<ViewDetections>> TwoWalkingPeople(const std::vector<Camera>& cameras, int frames) {
  std::vector<std::vector<ViewDetections>> streams(cameras.size());
  for (int t = 0; t < frames; ++t) {
    const double a = 0.05 * t, b = -0.04 * t + 1.0;
    const std::vector<Eigen::Matrix3Xd> people = {unit::Person(1.2 * std::cos(a), 1.2 * std::sin(a), a + M_PI / 2),
                                                  unit::Person(0.5 * std::cos(b), 0.5 * std::sin(b), b - M_PI / 2)};
    const FrameDetections frame = unit::ProjectPeople(cameras, Body25Layout(), people, unit::OwnerPaf(0.9, 0.0)).frame;
    for (size_t c = 0; c < cameras.size(); ++c) streams[c].push_back(frame[c]);
  }
  return streams;
}

// Two people in view at once: joints are only paired within a matched person, so the rig
// comes back exactly, in a z-up world with the people 1.75 m tall (their height is given).
TEST(UnitExtrinsicsFromPeople, ASyntheticRigFilmingTwoPeopleComesBackExactly) {
  const std::vector<Camera> truth = unit::Rig(6);
  PeopleExtrinsicsOptions options;
  options.person_height = 1.75;
  const PeopleExtrinsics result = CalibrateExtrinsicsFromPeople(truth, TwoWalkingPeople(truth, 100), options);
  const RigComparison cmp = CompareRigs(result.cameras, truth);
  EXPECT_NEAR(cmp.scale, 1.0, 0.03);  // the people's height gave metres
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_LT(cmp.rotation_deg[c], 0.05) << c;
    EXPECT_LT(cmp.centre_m[c], 0.005) << c;
    EXPECT_LT(result.rms_px[c], 0.1) << c;
    EXPECT_EQ(result.rejected[c], 0) << c;
    // Up is up: the camera's world height matches the truth's (the floor is at z = 0 in both).
    EXPECT_NEAR(result.cameras[c].center().z(), truth[c].center().z(), 0.1) << c;
  }
}

// Intrinsics only roughly known (two cameras' focal lengths 4 % off, as a phone's nominal
// value can be): with refine_focal the bundle adjustment finds the focal lengths again and
// the poses come back; without it, the wrong focal lengths bend the rig.
TEST(UnitExtrinsicsFromPeople, RoughFocalLengthsAreRefinedOnRequest) {
  const std::vector<Camera> truth = unit::Rig(5);
  std::vector<Camera> rough;
  for (size_t c = 0; c < truth.size(); ++c) {
    Eigen::Matrix3d K = truth[c].K();
    const double off = c == 1 ? 1.04 : c == 3 ? 0.96 : 1.0;
    K(0, 0) *= off;
    K(1, 1) *= off;
    rough.emplace_back(truth[c].name(), K, truth[c].cam_from_world(), truth[c].width(), truth[c].height());
  }
  const auto streams = TwoWalkingPeople(truth, 80);
  PeopleExtrinsicsOptions options;
  options.person_height = 1.75;
  const RigComparison kept = CompareRigs(CalibrateExtrinsicsFromPeople(rough, streams, options).cameras, truth);
  options.refine_focal = true;
  const PeopleExtrinsics refined = CalibrateExtrinsicsFromPeople(rough, streams, options);
  const RigComparison cmp = CompareRigs(refined.cameras, truth);
  double worst_kept = 0;
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_NEAR(refined.cameras[c].K()(0, 0), truth[c].K()(0, 0), 0.003 * truth[c].K()(0, 0)) << c;
    EXPECT_NEAR(refined.cameras[c].K()(1, 1), truth[c].K()(1, 1), 0.003 * truth[c].K()(1, 1)) << c;
    EXPECT_LT(cmp.rotation_deg[c], 0.1) << c;
    EXPECT_LT(cmp.centre_m[c], 0.01) << c;
    worst_kept = std::max(worst_kept, kept.rotation_deg[c]);
  }
  EXPECT_GT(worst_kept, 0.3);  // the rough intrinsics do spoil a rig that keeps them
}

// The scale check: a 16-camera ring calibrates from two walking people without
// diverging (the bundle adjustment's gauge is fixed, every camera is posed by PnP).
TEST(UnitExtrinsicsFromPeople, SixteenCamerasCalibrateWithoutDivergence) {
  const std::vector<Camera> truth = unit::Rig(16);
  const PeopleExtrinsics result = CalibrateExtrinsicsFromPeople(truth, TwoWalkingPeople(truth, 40));
  const RigComparison cmp = CompareRigs(result.cameras, truth);
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_LT(cmp.rotation_deg[c], 0.05) << c;
    EXPECT_LT(cmp.centre_m[c], 0.005) << c;
    EXPECT_LT(result.rms_px[c], 0.1) << c;
  }
}

TEST(UnitExtrinsicsFromPeople, ACameraThatSeesNobodySaysSo) {
  const std::vector<Camera> truth = unit::Rig(4);
  auto streams = TwoWalkingPeople(truth, 60);
  for (ViewDetections& v : streams[2]) v = ViewDetections::Empty(25, Body25Layout().limb_count());
  try {
    CalibrateExtrinsicsFromPeople(truth, streams);
    ADD_FAILURE() << "expected an error naming the camera";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera \"" + truth[2].name() + "\""), std::string::npos) << e.what();
  }
}

// The measure: Shelf's five cameras from the shared OpenPose detections alone (three
// or four people in view in every frame), against calibration.json after a similarity.
TEST(ShelfExtrinsics, TheFiveCamerasComeBackFromTheDetectionsAlone) {
  const std::vector<Camera> truth = LoadCalibration(kShelf + "/calibration.json");
  const auto streams = LoadDetectionStreams(kShelf + "/detection", truth);
  const PeopleExtrinsics result = CalibrateExtrinsicsFromPeople(truth, streams);
  const RigComparison cmp = CompareRigs(result.cameras, truth);
  for (size_t c = 0; c < truth.size(); ++c) {
    std::cout << truth[c].name() << ": rotation " << cmp.rotation_deg[c] << " deg, centre " << 100 * cmp.centre_m[c]
              << " cm, rms " << result.rms_px[c] << " px, " << result.observations[c] << " kept, "
              << result.rejected[c] << " rejected\n";
    // The aim is <= 1 deg, <= 5 cm; the association pass brings it to <= 0.3 deg and
    // 1.3 cm (0.6 deg, 3.9 cm without it).
    EXPECT_LT(cmp.rotation_deg[c], 0.45) << truth[c].name();
    EXPECT_LT(cmp.centre_m[c], 0.025) << truth[c].name();
  }
  // Metres from the people's height (1.70 m by default): Shelf's actors are close to it.
  EXPECT_NEAR(cmp.scale, 1.0, 0.1);
}

}  // namespace
}  // namespace tcap
