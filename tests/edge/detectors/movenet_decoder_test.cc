#include "edge/detectors/movenet_decoder.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tcap {
namespace {

constexpr int kRows = 16, kCols = 16;

// Empty heads on a 16 x 16 grid, stride 4 (a 64 x 64 input).
MoveNetHeads Blank() {
  MoveNetHeads h;
  h.rows = kRows;
  h.cols = kCols;
  h.stride = 4;
  h.keypoint_heatmap.assign(kRows * kCols * 17, 0.0f);
  h.center_heatmap.assign(kRows * kCols, 0.0f);
  h.keypoint_regress.assign(kRows * kCols * 34, 0.0f);
  h.keypoint_offset.assign(kRows * kCols * 34, 0.0f);
  h.box_scale.assign(kRows * kCols * 2, 0.0f);
  h.box_offset.assign(kRows * kCols * 2, 0.0f);
  return h;
}

size_t At(int y, int x, int channels, int c) { return (static_cast<size_t>(y) * kCols + x) * channels + c; }

// A person centred at cell (cy, cx) whose keypoint k sits at (cy + dy_k, cx + dx_k): the
// regression says so, the heatmap has a peak there of `peak`, the offset refines by +0.25.
void AddPerson(MoveNetHeads* h, int cy, int cx, float centre, float peak, int box_cells) {
  h->center_heatmap[At(cy, cx, 1, 0)] = centre;
  h->box_scale[At(cy, cx, 2, 0)] = h->box_scale[At(cy, cx, 2, 1)] = static_cast<float>(box_cells);
  for (int k = 0; k < 17; ++k) {
    const int dy = k % 3 - 1, dx = k / 6 - 1;  // within one cell of the centre
    h->keypoint_regress[At(cy, cx, 34, 2 * k)] = static_cast<float>(dy);
    h->keypoint_regress[At(cy, cx, 34, 2 * k + 1)] = static_cast<float>(dx);
    h->keypoint_heatmap[At(cy + dy, cx + dx, 17, k)] = peak;
    h->keypoint_offset[At(cy + dy, cx + dx, 34, 2 * k)] = 0.25f;
    h->keypoint_offset[At(cy + dy, cx + dx, 34, 2 * k + 1)] = 0.25f;
  }
}

TEST(MoveNetDecoder, TwoPeopleGiveTwoGroupsAtTheirPeaks) {
  MoveNetHeads h = Blank();
  AddPerson(&h, 4, 4, 0.9f, 0.8f, 6);
  AddPerson(&h, 11, 12, 0.7f, 0.6f, 6);
  const std::vector<MoveNetPerson> people = DecodeMoveNet(h);
  ASSERT_EQ(people.size(), 2u);
  EXPECT_NEAR(people[0].center_score, 0.9, 1e-6);  // highest centre first
  const int centres[2][2] = {{4, 4}, {11, 12}};
  for (int p = 0; p < 2; ++p) {
    for (int k = 0; k < 17; ++k) {
      const int dy = k % 3 - 1, dx = k / 6 - 1;
      EXPECT_NEAR(people[p].keypoints(0, k), (centres[p][1] + dx + 0.25) * 4, 1e-6) << p << " " << k;
      EXPECT_NEAR(people[p].keypoints(1, k), (centres[p][0] + dy + 0.25) * 4, 1e-6) << p << " " << k;
      // The peak times its distance weight exp(-d^2 / (0.3 * 16)), d^2 = 0 (regressed exactly).
      EXPECT_NEAR(people[p].keypoints(2, k), p == 0 ? 0.8 : 0.6, 1e-6);
    }
  }
  EXPECT_NEAR(people[0].score, 0.9 * 0.8, 1e-6);
  EXPECT_NEAR(people[1].score, 0.7 * 0.6, 1e-6);
  // Box: centre (4, 4) +- 3 cells, in input pixels.
  EXPECT_NEAR(people[0].box(0), 4.0, 1e-6);
  EXPECT_NEAR(people[0].box(3), 28.0, 1e-6);
}

TEST(MoveNetDecoder, KeypointSnapsToThePeakNearItsRegressionNotTheStrongest) {
  MoveNetHeads h = Blank();
  AddPerson(&h, 8, 8, 0.9f, 0.5f, 16);
  // A stronger nose peak 6 cells away (another person's nose, say): weight exp(-36 / 4.8) ~ 5e-4.
  h.keypoint_heatmap[At(8, 14, 17, 0)] = 0.99f;
  const std::vector<MoveNetPerson> people = DecodeMoveNet(h);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_NEAR(people[0].keypoints(0, 0), (8 - 1 + 0.25) * 4, 1e-6);  // nose: dy = -1, dx = -1
  EXPECT_NEAR(people[0].keypoints(2, 0), 0.5, 1e-6);
}

TEST(MoveNetDecoder, PersonBoxMasksPeaksOutsideIt) {
  MoveNetHeads h = Blank();
  AddPerson(&h, 8, 8, 0.9f, 0.5f, 2);  // box 2 x 2 cells: [7, 9) on both axes
  // Keypoint 16 is regressed to (8, 9), where its peak is: outside the box, so not found.
  const std::vector<MoveNetPerson> people = DecodeMoveNet(h, [] {
    MoveNetDecoderOptions o;
    o.min_person_score = 0;
    return o;
  }());
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].keypoints(2, 16), 0.0);  // nothing inside the box
  EXPECT_GT(people[0].keypoints(2, 4), 0.4);   // keypoint 4: (dy, dx) = (0, -1), inside
}

TEST(MoveNetDecoder, ThresholdsOnPersonAndKeypointScores) {
  MoveNetHeads h = Blank();
  AddPerson(&h, 4, 4, 0.9f, 0.8f, 6);
  AddPerson(&h, 11, 12, 0.3f, 0.6f, 6);  // person score 0.18: below the default 0.2
  EXPECT_EQ(DecodeMoveNet(h).size(), 1u);
  MoveNetDecoderOptions keep_all;
  keep_all.min_person_score = 0.0;
  EXPECT_EQ(DecodeMoveNet(h, keep_all).size(), 2u);
  // Keypoints at or under the floor do not count in the person score: half the keypoints of
  // person 0 at 0.1 leave its score centre x mean of the others.
  MoveNetHeads weak = Blank();
  AddPerson(&weak, 8, 8, 0.9f, 0.8f, 8);
  for (int k = 0; k < 8; ++k) {
    const int dy = k % 3 - 1, dx = k / 6 - 1;
    weak.keypoint_heatmap[At(8 + dy, 8 + dx, 17, k)] = 0.1f;
  }
  const std::vector<MoveNetPerson> people = DecodeMoveNet(weak);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_NEAR(people[0].score, 0.9 * 0.8, 1e-6);
  EXPECT_NEAR(people[0].keypoints(2, 0), 0.1, 1e-6);
}

TEST(MoveNetDecoder, CentresAreLocalMaximaAndAtMostMaxPeople) {
  MoveNetHeads h = Blank();
  // A plateau shoulder next to a peak is not a centre: (4, 5) is below (4, 4) within the 5x5 window.
  AddPerson(&h, 4, 4, 0.9f, 0.8f, 6);
  h.center_heatmap[At(4, 5, 1, 0)] = 0.85f;
  MoveNetDecoderOptions o;
  o.min_person_score = 0;
  EXPECT_EQ(DecodeMoveNet(h, o).size(), 1u);
  // Eight separate peaks, six kept.
  MoveNetHeads many = Blank();
  for (int i = 0; i < 8; ++i) many.center_heatmap[At(2 + 6 * (i / 3), 2 + 6 * (i % 3), 1, 0)] = 0.5f + 0.05f * i;
  EXPECT_EQ(DecodeMoveNet(many, o).size(), 6u);
}

TEST(MoveNetDecoder, RejectsMisSizedHeadsAndBadOptions) {
  MoveNetHeads h = Blank();
  h.keypoint_offset.pop_back();
  EXPECT_THROW(DecodeMoveNet(h), std::invalid_argument);
  MoveNetDecoderOptions o;
  o.peak_window = 4;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
