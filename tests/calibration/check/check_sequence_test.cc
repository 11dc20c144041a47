#include "calibration/check/check_sequence.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "synthetic/world.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

/// `camera` turned by `degrees` about `axis` (camera frame) around its centre, then its
/// centre moved by `move` (world metres).
Camera Moved(const Camera& camera, double degrees, const Eigen::Vector3d& axis,
             const Eigen::Vector3d& move = Eigen::Vector3d::Zero()) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(degrees * M_PI / 180, axis.normalized()).toRotationMatrix();
  Eigen::Matrix<double, 3, 4> cam_from_world;
  cam_from_world << turn * camera.R(), turn * (camera.t() - camera.R() * move);
  return Camera(camera.name(), camera.K(), cam_from_world, camera.width(), camera.height(), camera.distortion());
}

/// A synthetic run (3 people, 5 cameras, 300 frames at 25 Hz) whose camera `moved` is
/// replaced by `replacement` from frame `onset` on: each of its detections keeps its noise
/// but lands where the replacement sees the joint (false positives stay where they were).
struct SyntheticRun {
  std::vector<Camera> rig;
  std::vector<std::int64_t> ids;
  std::vector<FrameDetections> frames;
};

SyntheticRun MakeRun(int moved, int onset, double degrees, const Eigen::Vector3d& move) {
  SyntheticWorldOptions options;
  options.frame_count = 300;
  const SyntheticWorld world(options);
  SyntheticRun run{world.cameras(), {}, {}};
  const Camera& camera = world.cameras()[moved];
  const Camera replacement = Moved(camera, degrees, Eigen::Vector3d(0.3, 1, 0), move);
  for (int t = 0; t < world.frame_count(); ++t) {
    SyntheticFrame frame = world.Frame(t);
    for (size_t j = 0; t >= onset && j < frame.detections[moved].candidates.size(); ++j) {
      for (size_t k = 0; k < frame.detections[moved].candidates[j].size(); ++k) {
        const int owner = frame.candidate_person[moved][j][k];
        if (owner < 0) continue;
        const Eigen::Vector3d X = frame.truth[owner].joints.col(static_cast<Eigen::Index>(j)).head<3>();
        Eigen::Vector2d was, now;
        if (camera.Project(X, &was) && replacement.Project(X, &now))
          frame.detections[moved].candidates[j][k].pixel += now - was;
      }
    }
    run.ids.push_back(t);
    run.frames.push_back(std::move(frame.detections));
  }
  return run;
}

std::vector<int> Flagged(const SequenceCheck& check) {
  std::vector<int> out;
  for (size_t c = 0; c < check.cameras.size(); ++c)
    if (check.cameras[c].moved) out.push_back(static_cast<int>(c));
  return out;
}

TEST(SyntheticCalibrationCheck, ACameraTurnedTwoDegreesIsFlaggedAloneAtTheFrameItTurned) {
  const SyntheticRun run = MakeRun(2, 137, 2.0, Eigen::Vector3d::Zero());
  const SequenceCheck check = CheckSequence(run.rig, Body25Layout(), run.ids, run.frames);
  EXPECT_EQ(check.frames, 300);
  ASSERT_EQ(check.windows.size(), 6u);
  EXPECT_EQ(Flagged(check), std::vector<int>{2});
  const CameraCheck& c = check.cameras[2];
  EXPECT_NEAR(static_cast<double>(c.moved_at_frame), 137, 5);
  EXPECT_LT(c.before_px, 1.0);
  EXPECT_GT(c.after_px, 30.0);  // 2 deg at f = 1000 px is 35 px
}

TEST(SyntheticCalibrationCheck, ACameraMovedFiveCentimetresIsFlaggedAloneAtTheFrameItMoved) {
  const SyntheticRun run = MakeRun(3, 120, 0.0, Eigen::Vector3d(0.05, 0, 0));
  const SequenceCheck check = CheckSequence(run.rig, Body25Layout(), run.ids, run.frames);
  EXPECT_EQ(Flagged(check), std::vector<int>{3});
  EXPECT_NEAR(static_cast<double>(check.cameras[3].moved_at_frame), 120, 5);
}

TEST(SyntheticCalibrationCheck, AnUnmovedRigFlagsNothing) {
  const SyntheticRun run = MakeRun(0, 1000, 0.0, Eigen::Vector3d::Zero());
  const SequenceCheck check = CheckSequence(run.rig, Body25Layout(), run.ids, run.frames);
  EXPECT_FALSE(check.AnyMoved());
  for (const CameraCheck& c : check.cameras) EXPECT_LT(c.baseline_px, 1.0) << c.camera;
}

/// Shelf's detections against its calibration with camera `perturbed` turned (-1: none).
SequenceCheck CheckShelf(int perturbed, double degrees) {
  std::vector<Camera> rig = LoadCalibration(kShelf + "/calibration.json");
  const std::vector<FrameDetections> frames = LoadDetectionSequence(kShelf + "/detection", rig);
  if (perturbed >= 0) rig[perturbed] = Moved(rig[perturbed], degrees, Eigen::Vector3d(1, 1, 0));
  std::vector<std::int64_t> ids;
  for (size_t i = 0; i < frames.size(); ++i) ids.push_back(static_cast<std::int64_t>(i));
  return CheckSequence(rig, Body25Layout(), ids, frames);
}

TEST(ShelfCalibrationCheck, TheTrueCalibrationFlagsNothing) {
  const SequenceCheck check = CheckShelf(-1, 0);
  EXPECT_FALSE(check.AnyMoved());
  for (const CheckWindow& w : check.windows)
    for (size_t c = 0; c < w.cameras.size(); ++c) {
      EXPECT_FALSE(w.suspect[c]);
      // Shelf's detections are OpenPose's: a right camera's residuals are noisy but unshifted.
      if (w.judged[c]) {
        EXPECT_LT(w.cameras[c].shift_px, 5.0) << c;
      }
    }
}

TEST(ShelfCalibrationCheck, EachCameraTurnedOneDegreeIsFlaggedAlone) {
  for (int c = 0; c < 5; ++c) {
    const SequenceCheck check = CheckShelf(c, 1.0);
    EXPECT_EQ(Flagged(check), std::vector<int>{c});
    // Off from the first frame: flagged against the rig, at the first window.
    EXPECT_EQ(check.cameras[c].moved_at_frame, 0) << c;
    EXPECT_TRUE(check.cameras[c].against_rig) << c;
  }
}

TEST(ShelfCalibrationCheck, ACameraTurnedHalfADegreeMidRunIsFlaggedAtTheFrameItTurned) {
  const std::vector<Camera> rig = LoadCalibration(kShelf + "/calibration.json");
  std::vector<FrameDetections> frames = LoadDetectionSequence(kShelf + "/detection", rig);
  // Camera 1 turns about its centre at frame 173: its detections move by K R K^-1
  // (Shelf's cameras have no lens distortion), its calibration stays.
  const Camera& c = rig[1];
  const Eigen::Matrix3d H = c.K() * Moved(c, 0.5, Eigen::Vector3d(1, 1, 0)).R() * c.R().transpose() * c.K().inverse();
  for (size_t t = 173; t < frames.size(); ++t)
    for (auto& joint : frames[t][1].candidates)
      for (JointCandidate& k : joint) k.pixel = (H * k.pixel.homogeneous()).hnormalized();
  std::vector<std::int64_t> ids;
  for (size_t i = 0; i < frames.size(); ++i) ids.push_back(static_cast<std::int64_t>(i));
  const SequenceCheck check = CheckSequence(rig, Body25Layout(), ids, frames);
  EXPECT_EQ(Flagged(check), std::vector<int>{1});
  EXPECT_NEAR(static_cast<double>(check.cameras[1].moved_at_frame), 173, 5);
  EXPECT_FALSE(check.cameras[1].against_rig);
  EXPECT_GT(check.cameras[1].after_px, 8.0);  // 0.5 deg at f = 1100 px is 9.6 px
}

TEST(UnitCheckSequence, FrameIdsAndFramesMustMatch) {
  SyntheticWorldOptions options;
  options.frame_count = 2;
  const SyntheticWorld world(options);
  EXPECT_THROW(CheckSequence(world.cameras(), Body25Layout(), {0}, {world.Frame(0).detections, world.Frame(1).detections}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tcap
