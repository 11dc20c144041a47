#include "common/parts/part_observation.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(PartObservation, PartNamesAndKeypointCounts) {
  EXPECT_EQ(BodyPartName(BodyPart::kLeftHand), "left_hand");
  EXPECT_EQ(BodyPartName(BodyPart::kRightHand), "right_hand");
  EXPECT_EQ(BodyPartName(BodyPart::kFace), "face");
  EXPECT_EQ(BodyPartKeypointCount(BodyPart::kLeftHand), 21);
  EXPECT_EQ(BodyPartKeypointCount(BodyPart::kRightHand), 21);
  EXPECT_EQ(BodyPartKeypointCount(BodyPart::kFace), 68);
}

}  // namespace
}  // namespace tcap
