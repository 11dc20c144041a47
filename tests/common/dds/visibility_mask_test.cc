// Visibility masks <-> tcap_VisibilityMask (common/dds/convert_masks.cc): exact round trip,
// RLE compactness on a realistic mask, and validation errors that name their field.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/error_message.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/dds/convert.h"

namespace tcap::dds {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

/// A 480 x 270 mask (1920 x 1080 at scale 0.25) of four people, each an upright ellipse of
/// body size, two of them overlapping (the later one in front), like a rendered crowd.
MaskMessage RealisticMask() {
  MaskMessage m;
  m.header.camera_id = 3;
  m.header.frame_id = 41;
  m.header.capture_time_ns = 123456789;
  m.header.node_id = "fusion";
  m.width = 480;
  m.height = 270;
  m.full_width = 1920;
  m.full_height = 1080;
  m.falloff_px = 24.0;
  m.person_ids = {4, 9, 11, 17};
  m.labels.assign(static_cast<size_t>(m.width) * m.height, 0);
  const double cx[] = {80, 200, 240, 400}, cy[] = {140, 150, 130, 160}, rx[] = {30, 40, 35, 28}, ry[] = {100, 110, 105, 90};
  for (int p = 0; p < 4; ++p)
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const double dx = (x - cx[p]) / rx[p], dy = (y - cy[p]) / ry[p];
        if (dx * dx + dy * dy <= 1.0) m.labels[static_cast<size_t>(y) * m.width + x] = static_cast<uint8_t>(p + 1);
      }
  return m;
}

template <typename F>
std::string MalformedOf(F&& f) {
  return tcap::testing::ErrorMessage<MalformedSample>(f);
}

TEST(DdsVisibilityMaskTest, ConversionRoundTripIsExact) {
  const MaskMessage m = RealisticMask();
  auto wire = ToWire(m);
  EXPECT_EQ(wire->encoding, tcap_MASK_RLE);
  EXPECT_EQ(wire->width, 480);
  EXPECT_FLOAT_EQ(wire->scale, 0.25f);
  EXPECT_FLOAT_EQ(wire->falloff_radius, 6.0f);  // mask pixels
  EXPECT_FLOAT_EQ(wire->falloff_power, 1.0f);
  const MaskMessage back = FromWire(*wire);
  EXPECT_EQ(back, m);
}

TEST(DdsVisibilityMaskTest, RoundTripKeepsOddSizesAndEmptyMasks) {
  MaskMessage m;
  m.header.camera_id = 0;
  m.width = 160;
  m.height = 120;
  m.full_width = 640;
  m.full_height = 480;
  m.falloff_px = 10.0;
  m.labels.assign(160 * 120, 0);  // nobody in view
  EXPECT_EQ(FromWire(*ToWire(m)), m);
  // A run longer than 255 is split, and a single-pixel mask works.
  m.width = m.height = 1;
  m.full_width = m.full_height = 1;
  m.person_ids = {2};
  m.labels = {1};
  EXPECT_EQ(FromWire(*ToWire(m)), m);
}

TEST(DdsVisibilityMaskTest, RleIsCompactOnARealisticMask) {
  const MaskMessage m = RealisticMask();
  const std::vector<uint8_t> rle = EncodeMaskRle(m.labels);
  // 129,600 label bytes; a few runs per row of four people.
  EXPECT_LT(rle.size(), m.labels.size() / 20) << rle.size() << " bytes";
  EXPECT_EQ(DecodeMaskRle(rle.data(), rle.size(), m.labels.size(), "t"), m.labels);
  auto wire = ToWire(m);
  EXPECT_EQ(wire->labels._length, rle.size());
}

TEST(DdsVisibilityMaskTest, EveryValidationErrorNamesItsField) {
  struct Case {
    std::string field;
    std::function<void(MaskMessage&)> spoil;
  };
  const std::vector<Case> cases = {
      {"width", [](MaskMessage& m) { m.width = 0; }},
      {"width", [](MaskMessage& m) { m.width = 70000; }},
      {"height", [](MaskMessage& m) { m.height = -1; }},
      {"full_width", [](MaskMessage& m) { m.full_width = 100; }},
      {"full_height", [](MaskMessage& m) { m.full_height = 100; }},
      {"full_height", [](MaskMessage& m) { m.full_height = 1200; }},  // not the width's scale
      {"person_ids", [](MaskMessage& m) { m.person_ids.assign(256, 1); }},
      {"falloff_px", [](MaskMessage& m) { m.falloff_px = 0; }},
      {"falloff_px", [](MaskMessage& m) { m.falloff_px = std::numeric_limits<double>::quiet_NaN(); }},
      {"falloff_px", [](MaskMessage& m) { m.falloff_px = std::numeric_limits<double>::infinity(); }},
      {"labels", [](MaskMessage& m) { m.labels.pop_back(); }},
      {"labels", [](MaskMessage& m) { m.labels[1000] = 5; }},  // four people
  };
  for (const Case& c : cases) {
    MaskMessage m = RealisticMask();
    c.spoil(m);
    const std::string error = MalformedOf([&] { ToWire(m); });
    EXPECT_THAT(error, AllOf(HasSubstr("VisibilityMask (camera 3, frame 41)"), HasSubstr(c.field + ":"))) << c.field;
  }
}

TEST(DdsVisibilityMaskTest, MalformedReceivedSamplesNameTheirField) {
  struct Case {
    std::string field;
    std::function<void(tcap_VisibilityMask&)> spoil;
  };
  const std::vector<Case> cases = {
      {"width", [](tcap_VisibilityMask& s) { s.width = 0; }},
      {"height", [](tcap_VisibilityMask& s) { s.height = 0; }},
      {"scale", [](tcap_VisibilityMask& s) { s.scale = 0; }},
      {"scale", [](tcap_VisibilityMask& s) { s.scale = std::numeric_limits<float>::quiet_NaN(); }},
      {"falloff_radius", [](tcap_VisibilityMask& s) { s.falloff_radius = -1; }},
      {"falloff_power", [](tcap_VisibilityMask& s) { s.falloff_power = 2; }},
      {"encoding", [](tcap_VisibilityMask& s) { s.encoding = tcap_MASK_DEFLATE; }},
      {"labels", [](tcap_VisibilityMask& s) { s.labels._length -= 1; }},   // odd RLE byte count
      {"labels", [](tcap_VisibilityMask& s) { s.labels._length -= 2; }},   // too few labels
      {"labels", [](tcap_VisibilityMask& s) { s.labels._buffer[1] = 0; }}, // a zero run
      {"labels", [](tcap_VisibilityMask& s) { s.encoding = tcap_MASK_RAW; }},  // RLE bytes are no raw mask
      {"labels", [](tcap_VisibilityMask& s) { s.person_ids._length = 2; }},    // labels 3, 4 name nobody
      {"labels", [](tcap_VisibilityMask& s) { s.width = 479; }},               // decodes to too many
  };
  for (const Case& c : cases) {
    auto wire = ToWire(RealisticMask());
    c.spoil(*wire);
    const std::string error = MalformedOf([&] { FromWire(*wire); });
    EXPECT_THAT(error, AllOf(HasSubstr("VisibilityMask (camera 3, frame 41)"), HasSubstr(c.field + ":"))) << c.field;
  }
}

// Found by the dds_samples fuzz harness: a forged 65535 x 65535 mask made the decoder
// reserve 4 GiB for labels its few RLE bytes could never fill.
TEST(DdsVisibilityMaskTest, AMaskLargerThanItsRleBytesCanFillIsRefusedBeforeAllocating) {
  auto wire = ToWire(RealisticMask());
  wire->width = wire->height = 65535;
  wire->scale = 1;
  const std::string error = MalformedOf([&] { FromWire(*wire); });
  EXPECT_THAT(error, AllOf(HasSubstr("labels:"), HasSubstr("decode to at most"), HasSubstr("4294836225")));
}

TEST(DdsVisibilityMaskTest, RawMasksAreRead) {
  MaskMessage m = RealisticMask();
  auto wire = ToWire(m);
  // Replace the RLE bytes by the raw labels (the Owned sample frees them).
  dds_free(wire->labels._buffer);
  wire->labels._buffer = nullptr;
  uint8_t* raw = AllocSequence(&wire->labels, m.labels.size());
  std::copy(m.labels.begin(), m.labels.end(), raw);
  wire->encoding = tcap_MASK_RAW;
  EXPECT_EQ(FromWire(*wire), m);
}

}  // namespace
}  // namespace tcap::dds
