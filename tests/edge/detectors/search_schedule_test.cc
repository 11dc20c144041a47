#include "edge/detectors/search_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/support/error_message.h"

namespace tcap {
namespace {

// Runs frames 0..n-1 on one RoI (searching whenever due); returns which frames searched.
std::vector<int> SearchedFrames(SearchSchedule& schedule, int n, const PixelBox& roi, int skip_frame = -1) {
  std::vector<int> searched;
  for (int f = 0; f < n; ++f) {
    if (f == skip_frame) continue;
    const ViewFrame frame{f, 0, nullptr};
    if (!schedule.Due(frame, roi)) continue;
    schedule.Searched(frame, roi);
    searched.push_back(f);
  }
  return searched;
}

TEST(SearchSchedule, SearchesEveryIntervalFrames) {
  SearchSchedule every(1, 0.3, "test"), third(3, 0.3, "test");
  const PixelBox roi{100, 100, 50, 50};
  EXPECT_EQ(SearchedFrames(every, 5, roi), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(SearchedFrames(third, 7, roi), (std::vector<int>{0, 3, 6}));
}

TEST(SearchSchedule, FollowsTheRoiByOverlapAndRestartsAfterASkippedFrame) {
  SearchSchedule schedule(3, 0.3, "test");
  const PixelBox roi{100, 100, 50, 50};
  ASSERT_TRUE(schedule.Due({0, 0, nullptr}, roi));
  schedule.Searched({0, 0, nullptr}, roi);
  EXPECT_FALSE(schedule.Due({1, 0, nullptr}, PixelBox{110, 105, 50, 50})) << "the same RoI, moved a little";
  EXPECT_TRUE(schedule.Due({1, 0, nullptr}, PixelBox{300, 100, 50, 50})) << "another RoI";
  EXPECT_TRUE(schedule.Due({1, 1, nullptr}, roi)) << "another view";
  SearchSchedule fresh(3, 0.3, "test");
  EXPECT_EQ(SearchedFrames(fresh, 6, roi, /*skip_frame=*/1), (std::vector<int>{0, 2, 5}));
}

TEST(SearchSchedule, RejectsBadSettingsNamingTheCaller) {
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([] { SearchSchedule(0, 0.3, "X"); }).find("X: the search interval"),
            std::string::npos);
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([] { SearchSchedule(2, 1.5, "HandTrackingOptions"); })
                .find("HandTrackingOptions: the RoI overlap"),
            std::string::npos);
}

}  // namespace
}  // namespace tcap
