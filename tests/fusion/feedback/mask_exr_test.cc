// Visibility masks as OpenEXR (fusion/feedback/mask_exr.h) and the wire message <->
// OccupancyMap conversion (fusion/feedback/mask_message.h).

#include "fusion/feedback/mask_exr.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fusion/feedback/mask_message.h"

namespace tcap {
namespace {

/// A 40 x 20 mask (160 x 80 image at scale 0.25) of two people: ids 5 and 12.
OccupancyMap TwoPeople() {
  std::vector<uint8_t> labels(40 * 20, 0);
  for (int y = 5; y < 15; ++y) {
    for (int x = 5; x < 12; ++x) labels[y * 40 + x] = 1;
    for (int x = 25; x < 33; ++x) labels[y * 40 + x] = 2;
  }
  return OccupancyMap::FromLabels(40, 20, 160, 80, {5, 12}, labels, 16.0);
}

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tcap_mask_exr_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(MaskExr, WrittenChannelsReadBackWithTheirTau) {
  const OccupancyMap map = TwoPeople();
  const std::string path = TempPath("two.exr");
  WriteMaskExr(path, map);
  const MaskExrImage image = ReadMaskExr(path);
  EXPECT_EQ(image.width, 40);
  EXPECT_EQ(image.height, 20);
  ASSERT_EQ(image.channels.size(), 2u);
  ASSERT_TRUE(image.channels.count("person_5"));
  ASSERT_TRUE(image.channels.count("person_12"));
  EXPECT_EQ(image.channels.at("person_5"), map.TauImage(0));
  EXPECT_EQ(image.channels.at("person_12"), map.TauImage(1));
  // Inside person 5, 1; at person 12's centre, person 5's tau has fallen to 0.
  EXPECT_FLOAT_EQ(image.channels.at("person_5")[10 * 40 + 8], 1.0f);
  EXPECT_FLOAT_EQ(image.channels.at("person_5")[10 * 40 + 29], 0.0f);
  // One mask pixel (4 image pixels) right of person 5: 1 - 4 / 16.
  EXPECT_NEAR(image.channels.at("person_5")[10 * 40 + 12], 0.75f, 1e-5);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(MaskExr, AMapWithoutPeopleIsStillAnImage) {
  const OccupancyMap map = OccupancyMap::FromLabels(8, 4, 32, 16, {}, std::vector<uint8_t>(32, 0), 8.0);
  const std::string path = TempPath("empty.exr");
  WriteMaskExr(path, map);
  const MaskExrImage image = ReadMaskExr(path);
  ASSERT_EQ(image.channels.size(), 1u);
  EXPECT_EQ(image.channels.at("background"), std::vector<float>(32, 0.0f));
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(MaskExr, UnreadableFilesNameThePath) {
  EXPECT_THROW(ReadMaskExr("/nonexistent/x.exr"), std::runtime_error);
  EXPECT_THROW(WriteMaskExr("/nonexistent/dir/x.exr", TwoPeople()), std::runtime_error);
}

TEST(MaskExr, DumpNamesCarryFrameAndCamera) {
  EXPECT_EQ(MaskExrPath("/tmp/m", 42, 3), "/tmp/m/000042_3.exr");
}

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
