// Visibility masks as OpenEXR (common/occupancy/mask_exr.h).

#include "common/occupancy/mask_exr.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/two_people_mask.h"

namespace tcap {
namespace {

using testing_masks::TwoPeople;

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

}  // namespace
}  // namespace tcap
