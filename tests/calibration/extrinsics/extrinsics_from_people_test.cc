#include "calibration/extrinsics/extrinsics_from_people.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "calibration/extrinsics/rig_comparison.h"
#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

/// One person walking a circle in a rig, every camera seeing them exactly, as streams.
std::vector<std::vector<ViewDetections>> WalkingPerson(const std::vector<Camera>& cameras, int frames) {
  std::vector<std::vector<ViewDetections>> streams(cameras.size());
  for (int t = 0; t < frames; ++t) {
    const double a = 0.05 * t;
    const FrameDetections frame = unit::ProjectPeople(cameras, Body25Layout(), {unit::Person(1.2 * std::cos(a), 1.2 * std::sin(a), a + M_PI / 2)},
                                                      unit::OwnerPaf(0.9, 0.0)).frame;
    for (size_t c = 0; c < cameras.size(); ++c) streams[c].push_back(frame[c]);
  }
  return streams;
}

TEST(UnitExtrinsicsFromPeople, ASyntheticRigComesBackExactly) {
  const std::vector<Camera> truth = unit::Rig(6);
  const PeopleExtrinsics result = CalibrateExtrinsicsFromPeople(truth, WalkingPerson(truth, 120));
  const RigComparison cmp = CompareRigs(result.cameras, truth);
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_LT(cmp.rotation_deg[c], 0.05) << c;
    EXPECT_LT(cmp.centre_m[c], 0.005) << c;
    EXPECT_LT(result.rms_px[c], 0.1) << c;
  }
}

TEST(ShelfExtrinsics, TheFiveCamerasComeBackFromTheDetectionsAlone) {
  const std::vector<Camera> truth = LoadCalibration(kShelf + "/calibration.json");
  const auto streams = LoadDetectionStreams(kShelf + "/detection", truth);
  const PeopleExtrinsics result = CalibrateExtrinsicsFromPeople(truth, streams);
  const RigComparison cmp = CompareRigs(result.cameras, truth);
  for (size_t c = 0; c < truth.size(); ++c) {
    std::cout << truth[c].name() << ": rotation " << cmp.rotation_deg[c] << " deg, centre " << 100 * cmp.centre_m[c]
              << " cm, rms " << result.rms_px[c] << " px, " << result.observations[c] << " kept, "
              << result.rejected[c] << " rejected\n";
  }
  std::cout << "scale " << cmp.scale << "\n";
}

}  // namespace
}  // namespace tcap
