#include "calibration/sync/frame_offsets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

/// Camera c's stream starts `shift[c]` frames into the synchronised sequence `frames`
/// ([frame][camera]); the offsets that undo it are max(shift) - shift[c].
std::vector<std::vector<ViewDetections>> Shifted(const std::vector<FrameDetections>& frames,
                                                 const std::vector<int>& shift) {
  std::vector<std::vector<ViewDetections>> streams(shift.size());
  for (size_t c = 0; c < shift.size(); ++c)
    for (size_t k = shift[c]; k < frames.size(); ++k) streams[c].push_back(frames[k][c]);
  return streams;
}

std::vector<int> Expected(const std::vector<int>& shift) {
  const int top = *std::max_element(shift.begin(), shift.end());
  std::vector<int> out;
  for (int s : shift) out.push_back(top - s);
  return out;
}

/// One person walking a circle of 1 m radius at about 1 m/s, seen exactly by every camera.
std::vector<FrameDetections> Walk(const std::vector<Camera>& cameras, int frames) {
  std::vector<FrameDetections> out;
  for (int t = 0; t < frames; ++t) {
    const double a = 0.04 * t;
    out.push_back(unit::ProjectPeople(cameras, Body25Layout(), {unit::Person(std::cos(a), std::sin(a), a + M_PI / 2)},
                                      unit::OwnerPaf(0.9, 0.0))
                      .frame);
  }
  return out;
}

TEST(UnitFrameOffsets, KnownShiftsOfAWalkingPersonAreRecoveredExactly) {
  const std::vector<Camera> cameras = unit::Rig(6);
  const std::vector<FrameDetections> frames = Walk(cameras, 120);
  for (const std::vector<int>& shift : {std::vector<int>{0, 0, 0, 0, 0, 0}, std::vector<int>{0, 3, 10, 7, 1, 5},
                                        std::vector<int>{9, 0, 4, 10, 2, 6}}) {
    const FrameOffsets result = EstimateFrameOffsets(cameras, Shifted(frames, shift));
    EXPECT_EQ(result.offsets, Expected(shift));
    for (size_t c = 0; c < cameras.size(); ++c) {
      EXPECT_GT(result.confidence[c], 0.5) << c;
      EXPECT_EQ(result.overlapping_cameras[c], 5) << c;
      EXPECT_LT(result.cost[c], 1e-6) << c;  // exact projections: the rays meet
    }
  }
}

TEST(UnitFrameOffsets, ACameraThatSeesNobodyIsLeftAtZeroWithNoConfidence) {
  const std::vector<Camera> cameras = unit::Rig(4);
  std::vector<std::vector<ViewDetections>> streams = Shifted(Walk(cameras, 100), {0, 4, 2, 0});
  for (ViewDetections& view : streams[3]) view = ViewDetections::Empty(25, Body25Layout().limb_count());
  const FrameOffsets result = EstimateFrameOffsets(cameras, streams);
  EXPECT_EQ(result.overlapping_cameras[3], 0);
  EXPECT_EQ(result.confidence[3], 0.0);
  // The three that see the person are still synchronised among themselves.
  EXPECT_EQ(result.offsets[0] - result.offsets[1], 4);
  EXPECT_EQ(result.offsets[2] - result.offsets[1], 2);
}

TEST(UnitFrameOffsets, BadInputIsRejectedWithTheReason) {
  const std::vector<Camera> cameras = unit::Rig(3);
  EXPECT_THROW(EstimateFrameOffsets({cameras[0]}, {{}}), std::invalid_argument);
  EXPECT_THROW(EstimateFrameOffsets(cameras, {{}, {}}), std::invalid_argument);
  FrameOffsetOptions o;
  o.truncate_distance = 0;
  EXPECT_NE(unit::InvalidArgumentMessage([&] { o.Validate(); }).find("truncate_distance"), std::string::npos);
  o = {};
  o.max_offset = -1;
  EXPECT_NE(unit::InvalidArgumentMessage([&] { o.Validate(); }).find("max_offset"), std::string::npos);
}

// The measure: Shelf's five streams shifted by known offsets, several patterns with
// cameras up to 10 frames apart, are recovered exactly from the shared OpenPose detections.
TEST(ShelfFrameOffsets, KnownShiftsOfTheRealDetectionsAreRecoveredExactly) {
  const std::vector<Camera> cameras = LoadCalibration(kShelf + "/calibration.json");
  const std::vector<FrameDetections> frames = LoadDetectionSequence(kShelf + "/detection", cameras);
  for (const std::vector<int>& shift : {std::vector<int>{0, 0, 0, 0, 0}, std::vector<int>{0, 10, 3, 7, 1},
                                        std::vector<int>{10, 0, 5, 2, 8}, std::vector<int>{4, 4, 0, 9, 6},
                                        std::vector<int>{1, 2, 3, 4, 5}}) {
    const FrameOffsets result = EstimateFrameOffsets(cameras, Shifted(frames, shift));
    EXPECT_EQ(result.offsets, Expected(shift));
    for (size_t c = 0; c < cameras.size(); ++c) EXPECT_GT(result.confidence[c], 0.5) << c;
  }
}

}  // namespace
}  // namespace tcap
