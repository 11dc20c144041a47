#include "calibration/check/calibration_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

/// Residuals of a five-camera rig: per camera and frame 40 vectors of Gaussian noise
/// (4 px per axis) around the camera's shift at that frame.
class Residuals {
 public:
  explicit Residuals(int cameras) : shifts_(cameras, Eigen::Vector2d::Zero()) {}
  /// Camera `c` is shifted by `shift` from `frame` on.
  void Shift(int c, int frame, const Eigen::Vector2d& shift) { steps_.push_back({c, frame, shift}); }
  std::vector<std::vector<Eigen::Vector2d>> Frame(int frame) {
    std::normal_distribution<double> noise(0.0, 4.0);
    std::vector<std::vector<Eigen::Vector2d>> out(shifts_.size());
    for (size_t c = 0; c < shifts_.size(); ++c) {
      Eigen::Vector2d shift = Eigen::Vector2d::Zero();
      for (const Step& s : steps_)
        if (s.camera == static_cast<int>(c) && frame >= s.frame) shift = s.shift;
      for (int i = 0; i < 40; ++i) out[c].push_back(shift + Eigen::Vector2d(noise(rng_), noise(rng_)));
    }
    return out;
  }

 private:
  struct Step {
    int camera, frame;
    Eigen::Vector2d shift;
  };
  std::vector<Eigen::Vector2d> shifts_;
  std::vector<Step> steps_;
  std::mt19937 rng_{7};
};

/// Feeds frames [0, frames) and returns the closed windows, Finish's included.
std::vector<CheckWindow> Feed(CalibrationChecker* checker, Residuals* residuals, int frames) {
  std::vector<CheckWindow> windows;
  for (int f = 0; f < frames; ++f)
    if (auto w = checker->AddResiduals(f, residuals->Frame(f))) windows.push_back(*w);
  if (auto w = checker->Finish()) windows.push_back(*w);
  return windows;
}

TEST(UnitCalibrationChecker, NoiseAloneFlagsNothingAndSetsTheBaselines) {
  CalibrationChecker checker(unit::Rig(5));
  Residuals residuals(5);
  const std::vector<CheckWindow> windows = Feed(&checker, &residuals, 400);
  ASSERT_EQ(windows.size(), 8u);
  for (const CheckWindow& w : windows) {
    EXPECT_EQ(w.frames, 50);
    for (size_t c = 0; c < 5; ++c) {
      EXPECT_TRUE(w.judged[c]);
      EXPECT_FALSE(w.suspect[c]);
      EXPECT_EQ(w.cameras[c].count, 2000u);
      // |N(0, 4 I)| has median 4 sqrt(2 ln 2) = 4.71 px and p90 4 sqrt(2 ln 10) = 8.58 px.
      EXPECT_NEAR(w.cameras[c].median_px, 4.71, 0.3);
      EXPECT_NEAR(w.cameras[c].p90_px, 8.58, 0.5);
      EXPECT_LT(w.cameras[c].shift_px, 0.5);
    }
  }
  for (const CameraCheck& c : checker.cameras()) {
    EXPECT_FALSE(c.moved);
    EXPECT_EQ(c.moved_at_frame, -1);
    EXPECT_LT(c.baseline_px, 0.5);
  }
  EXPECT_EQ(windows[1].first_frame, 50);
  EXPECT_EQ(windows[1].last_frame, 99);
}

TEST(UnitCalibrationChecker, ACameraThatMovesIsFlaggedAtTheFrameItMoved) {
  CalibrationChecker checker(unit::Rig(5));
  Residuals residuals(5);
  residuals.Shift(3, 237, Eigen::Vector2d(12, -9));
  // Its error leaks into the cameras it helps triangulate, by less than its own.
  residuals.Shift(1, 237, Eigen::Vector2d(6, -4));
  const std::vector<CheckWindow> windows = Feed(&checker, &residuals, 400);
  for (size_t c = 0; c < 5; ++c) EXPECT_EQ(checker.cameras()[c].moved, c == 3) << c;
  const CameraCheck& moved = checker.cameras()[3];
  EXPECT_NEAR(static_cast<double>(moved.moved_at_frame), 237, 3);
  EXPECT_FALSE(moved.against_rig);
  EXPECT_LT(moved.before_px, 0.5);  // its baseline
  EXPECT_NEAR(moved.after_px, 15.0, 1.0);
  // Window 4 (200-249) holds the move in its last 13 frames, too few to shift its median;
  // windows 5-7 are suspect, and the onset search looks back into window 4.
  EXPECT_FALSE(windows[4].suspect[3]);
  EXPECT_TRUE(windows[5].suspect[3]);
  EXPECT_EQ(checker.cameras()[3].suspect_windows, 3);
}

TEST(UnitCalibrationChecker, ACameraOffFromTheStartIsFlaggedAgainstTheRig) {
  CalibrationChecker checker(unit::Rig(4));
  Residuals residuals(4);
  residuals.Shift(0, 0, Eigen::Vector2d(0, 10));
  Feed(&checker, &residuals, 200);
  const CameraCheck& c = checker.cameras()[0];
  ASSERT_TRUE(c.moved);
  EXPECT_EQ(c.moved_at_frame, 0);
  EXPECT_TRUE(c.against_rig);
  EXPECT_TRUE(std::isnan(c.baseline_px));  // never a window it was not suspect in
  EXPECT_LT(c.before_px, 0.5);              // the other cameras' shift
  EXPECT_NEAR(c.after_px, 10.0, 1.0);
  for (size_t k = 1; k < 4; ++k) EXPECT_FALSE(checker.cameras()[k].moved);
}

TEST(UnitCalibrationChecker, ShiftsBelowTheFloorOrSharedByTheRigAreNotFlagged) {
  CalibrationChecker checker(unit::Rig(5));
  Residuals residuals(5);
  residuals.Shift(2, 100, Eigen::Vector2d(4, 0));  // below min_shift_px
  for (int c = 0; c < 5; ++c) residuals.Shift(c == 2 ? 2 : c, 200, Eigen::Vector2d(10, 10));  // all at once
  Feed(&checker, &residuals, 400);
  for (const CameraCheck& c : checker.cameras()) EXPECT_FALSE(c.moved) << c.camera;
}

TEST(UnitCalibrationChecker, AWindowWithoutEnoughResidualsIsNotJudged) {
  CalibrationChecker checker(unit::Rig(3));
  std::vector<std::vector<Eigen::Vector2d>> few(3, std::vector<Eigen::Vector2d>(1, Eigen::Vector2d(30, 0)));
  for (int f = 0; f < 50; ++f) checker.AddResiduals(f, few);
  const std::optional<CheckWindow> w = checker.AddResiduals(50, few);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->cameras[0].count, 50u);
  EXPECT_FALSE(w->judged[0]);
  EXPECT_FALSE(w->suspect[0]);
  EXPECT_DOUBLE_EQ(checker.cameras()[0].latest.shift_px, 30.0);
}

TEST(UnitCalibrationChecker, AMoveIsDescribedAgainstItsBaselineOrTheRig) {
  CameraCheck c;
  c.camera = "cam2";
  c.moved = true;
  c.moved_at_frame = 137;
  c.before_px = 0.24;
  c.after_px = 38.42;
  EXPECT_EQ(DescribeMove(c), "camera cam2 moved at about frame 137: residual shift 0.2 px -> 38.4 px");
  c.against_rig = true;
  c.moved_at_frame = 0;
  EXPECT_EQ(DescribeMove(c), "camera cam2 moved at about frame 0: residual shift 38.4 px where the other cameras "
                             "show 0.2 px (off from its first frames)");
}

TEST(UnitCalibrationChecker, BadInputIsRejectedWithTheReason) {
  EXPECT_NE(unit::InvalidArgumentMessage([] { CalibrationChecker c(unit::Rig(2)); }).find("at least 3 cameras"),
            std::string::npos);
  CalibrationChecker checker(unit::Rig(3));
  const std::vector<std::vector<Eigen::Vector2d>> empty(3);
  checker.AddResiduals(10, empty);
  EXPECT_NE(unit::InvalidArgumentMessage([&] { checker.AddResiduals(9, empty); }).find("increasing order"),
            std::string::npos);
  EXPECT_NE(unit::InvalidArgumentMessage([&] { checker.AddResiduals(11, {{}}); }).find("1 residual lists"),
            std::string::npos);
  for (auto [field, breaks] : std::vector<std::pair<std::string, std::function<void(CalibrationCheckOptions&)>>>{
           {"window_frames", [](CalibrationCheckOptions& o) { o.window_frames = 0; }},
           {"rig_ratio", [](CalibrationCheckOptions& o) { o.rig_ratio = 1.0; }},
           {"baseline_min_px", [](CalibrationCheckOptions& o) { o.baseline_min_px = 0; }},
           {"persist_windows", [](CalibrationCheckOptions& o) { o.persist_windows = 0; }},
           {"gate_fraction", [](CalibrationCheckOptions& o) { o.gate_fraction = 0; }}}) {
    CalibrationCheckOptions o;
    breaks(o);
    EXPECT_NE(unit::InvalidArgumentMessage([&] { o.Validate(); }).find(field), std::string::npos) << field;
  }
}

}  // namespace
}  // namespace tcap
