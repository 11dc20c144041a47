// The wire message <-> OccupancyMap conversion (common/dds/mask_message.h).

#include "common/dds/mask_message.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/two_people_mask.h"

namespace tcap {
namespace {

using testing_masks::TwoPeople;

TEST(MaskMessage, OccupancySurvivesTheWire) {
  const OccupancyMap map = TwoPeople();
  Eigen::Matrix3d K;
  K << 100, 0, 80, 0, 100, 40, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> pose = Eigen::Matrix<double, 3, 4>::Zero();
  pose.leftCols<3>().setIdentity();
  const Camera camera("c", K, pose, 160, 80);
  dds::Header header;
  header.camera_id = 1;
  header.frame_id = 7;
  const dds::MaskMessage message = MaskFromOccupancy(map, camera, header);
  const dds::MaskMessage received = dds::FromWire(*dds::ToWire(message));
  EXPECT_EQ(received, message);
  const OccupancyMap rebuilt = OccupancyFromMask(received);
  EXPECT_EQ(rebuilt.person_ids(), map.person_ids());
  EXPECT_EQ(rebuilt.labels(), map.labels());
  EXPECT_EQ(rebuilt.TauImage(0), map.TauImage(0));
  EXPECT_EQ(rebuilt.TauImage(1), map.TauImage(1));
  ViewDetections view = ViewDetections::Empty(2, 0);
  JointCandidate c;
  c.pixel = {34, 40};
  view.candidates[0].push_back(c);
  AttachOccupancy(rebuilt, &view);
  EXPECT_EQ(view.tau_person_ids, (std::vector<int>{5, 12}));
  ASSERT_EQ(view.candidates[0][0].tau.size(), 2u);
  EXPECT_FLOAT_EQ(view.candidates[0][0].tau[0], 1.0f);
}

}  // namespace
}  // namespace tcap
