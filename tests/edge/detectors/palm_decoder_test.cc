#include "edge/detectors/palm_decoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "edge/detectors/palm_hand_detector.h"

namespace tcap {
namespace {

TEST(PalmDecoder, AnchorsOfThe256PalmModel) {
  const std::vector<PalmAnchor> a = PalmAnchors(256);
  ASSERT_EQ(a.size(), 2944u);  // the model's [1, 2944, 19]
  EXPECT_EQ(a[0], PalmAnchor(0.5 / 32, 0.5 / 32));
  EXPECT_EQ(a[1], a[0]);                            // two per cell
  EXPECT_EQ(a[2], PalmAnchor(1.5 / 32, 0.5 / 32));  // x runs fastest
  EXPECT_EQ(a[2047], PalmAnchor(31.5 / 32, 31.5 / 32));
  EXPECT_EQ(a[2048], PalmAnchor(0.5 / 16, 0.5 / 16));  // stride 16
  EXPECT_EQ(a[2560], PalmAnchor(0.5 / 8, 0.5 / 8));    // three stride-32 layers: 6 per cell
  EXPECT_EQ(a[2565], a[2560]);
  EXPECT_EQ(a[2566], PalmAnchor(1.5 / 8, 0.5 / 8));
  EXPECT_EQ(a[2943], PalmAnchor(7.5 / 8, 7.5 / 8));
}

// The anchor table @vladmandic/human ships for this model (src/hand/handposeanchors.ts).
TEST(PalmDecoder, AnchorsMatchHumansTable) {
  const std::filesystem::path table =
      std::filesystem::path(TCAP_SOURCE_DIR) / "build/npm/node_modules/@vladmandic/human/src/hand/handposeanchors.ts";
  if (!std::filesystem::exists(table)) GTEST_SKIP() << table << " absent: run scripts/fetch_models.sh";
  std::ifstream in(table);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex entry(R"(x:\s*([0-9.]+),\s*y:\s*([0-9.]+))");
  const std::vector<PalmAnchor> anchors = PalmAnchors(256);
  size_t i = 0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator(); ++it, ++i) {
    ASSERT_LT(i, anchors.size());
    EXPECT_NEAR(anchors[i].x(), std::stod((*it)[1]), 1e-9) << i;
    EXPECT_NEAR(anchors[i].y(), std::stod((*it)[2]), 1e-9) << i;
  }
  EXPECT_EQ(i, anchors.size());
}

std::vector<float> Silent(size_t anchors) {
  std::vector<float> raw(anchors * 19, 0.0f);
  for (size_t i = 0; i < anchors; ++i) raw[i * 19] = -50.0f;
  return raw;
}

TEST(PalmDecoder, DecodesAKnownBoxAndKeypoints) {
  const std::vector<PalmAnchor> anchors = PalmAnchors(256);
  std::vector<float> raw = Silent(anchors.size());
  const size_t i = 2048 + 2 * (16 * 5 + 7);  // stride 16, cell (x 7, y 5): anchor (120, 88) px
  float* v = raw.data() + i * 19;
  v[0] = 2.0f;
  v[1] = 4, v[2] = -2, v[3] = 40, v[4] = 30;
  for (int k = 0; k < 7; ++k) v[5 + 2 * k] = static_cast<float>(k), v[6 + 2 * k] = static_cast<float>(-k);
  const std::vector<Palm> palms = DecodePalms(raw, anchors, 256);
  ASSERT_EQ(palms.size(), 1u);
  EXPECT_NEAR(palms[0].score, 1 / (1 + std::exp(-2.0)), 1e-9);
  EXPECT_NEAR(palms[0].centre.x(), 124, 1e-9);
  EXPECT_NEAR(palms[0].centre.y(), 86, 1e-9);
  EXPECT_NEAR(palms[0].size.x(), 40, 1e-9);
  EXPECT_NEAR(palms[0].size.y(), 30, 1e-9);
  EXPECT_NEAR(palms[0].keypoints(0, 6), 126, 1e-9);
  EXPECT_NEAR(palms[0].keypoints(1, 6), 82, 1e-9);
  // Below min_score (0.5): logit 0 -> 0.5 passes, -0.1 does not.
  v[0] = -0.1f;
  EXPECT_TRUE(DecodePalms(raw, anchors, 256).empty());
  raw.pop_back();
  EXPECT_THROW(DecodePalms(raw, anchors, 256), std::invalid_argument);
}

TEST(PalmDecoder, WeightedNmsAveragesOverlapsAndKeepsOthers) {
  Palm a, b, c;
  a.centre = {100, 100}, a.size = {40, 40}, a.score = 0.9;
  b.centre = {104, 100}, b.size = {40, 40}, b.score = 0.6;  // IoU 0.82 with a
  c.centre = {200, 100}, c.size = {40, 40}, c.score = 0.7;
  const std::vector<Palm> kept = WeightedNms({b, c, a}, 0.3);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_NEAR(kept[0].score, 0.9, 1e-12);
  EXPECT_NEAR(kept[0].centre.x(), (0.9 * 100 + 0.6 * 104) / 1.5, 1e-9);
  EXPECT_NEAR(kept[1].centre.x(), 200, 1e-12);
}

TEST(PalmDecoder, HandBoxExtendsTowardTheFingers) {
  Palm p;
  p.centre = {100, 100};
  p.size = {40, 30};
  p.keypoints.col(0) = Eigen::Vector2d(100, 120);  // wrist below
  p.keypoints.col(2) = Eigen::Vector2d(100, 80);   // middle finger MCP above: fingers point up
  const PixelBox box = HandBoxOfPalm(p, 2.0, 0.5);
  EXPECT_NEAR(box.width, 80, 1e-9);
  EXPECT_NEAR(box.x + 0.5 * box.width, 100, 1e-9);
  EXPECT_NEAR(box.y + 0.5 * box.height, 80, 1e-9);  // 0.5 x 40 px toward the fingers
}

}  // namespace
}  // namespace tcap
