// FourDAssociator's identities on hand-made frames: a person the tracker missed for a few
// frames keeps their id when they reappear away from where the track expected them.
#include "fusion/association/four_d_associator.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

/// Every frame of one person at `position` (x, y), seen exactly by every camera.
FrameDetections Seen(const std::vector<Camera>& cameras, double x, double y) {
  return unit::ProjectPeople(cameras, Body25Layout(), {unit::Person(x, y)}, unit::OwnerPaf(0.9, 0.05)).frame;
}

FrameDetections Unseen(const std::vector<Camera>& cameras) {
  return FrameDetections(cameras.size(), ViewDetections::Empty(Body25Layout().joint_count(), Body25Layout().limb_count()));
}

TEST(UnitFourDAssociator, APersonMissedForAFewFramesKeepsTheirIdWhereverTheyReappearNearby) {
  const std::vector<Camera> cameras = unit::Rig(4);
  AssociationOptions options;
  options.smoothing = false;
  FourDAssociator associator(cameras, Body25Layout(), options);
  int id = -1;
  for (int t = 0; t < 10; ++t) {
    const std::vector<Skeleton3D> people = associator.Process(Seen(cameras, 0.0, 0.0));
    ASSERT_EQ(people.size(), 1u) << t;
    id = people[0].id;
  }
  // Three frames unseen (fewer than max_missed_frames: the track is missed, not lost), then
  // back 0.64 m away, diagonally to every camera: beyond the tracking edges (track_distance), the duplicate
  // radius and the track, so it comes back as a proposal of its own.
  for (int t = 0; t < 3; ++t) EXPECT_TRUE(associator.Process(Unseen(cameras)).empty());
  ASSERT_GT(0.64, options.duplicate_distance);
  AssociationStats stats;
  const std::vector<Skeleton3D> back = associator.Process(Seen(cameras, 0.45, 0.45), &stats);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, id);
  EXPECT_EQ(stats.born, 0);
  EXPECT_EQ(stats.reidentified, 1);
  // And only once: the missed track became the newborn, there is no second copy of them.
  EXPECT_EQ(associator.Process(Seen(cameras, 0.45, 0.45)).size(), 1u);
}

TEST(UnitFourDAssociator, SomebodyNewFarFromAMissedPersonGetsANewId) {
  const std::vector<Camera> cameras = unit::Rig(4);
  FourDAssociator associator(cameras, Body25Layout());
  int id = -1;
  for (int t = 0; t < 10; ++t) id = associator.Process(Seen(cameras, 0.0, 0.0)).at(0).id;
  associator.Process(Unseen(cameras));
  const std::vector<Skeleton3D> other = associator.Process(Seen(cameras, 1.5, 1.0));
  ASSERT_EQ(other.size(), 1u);
  EXPECT_NE(other[0].id, id);
}

}  // namespace
}  // namespace tcap
