// `tcap view` in a real browser: a synthetic finished run (two walking people with fitted
// bodies, hands and faces, a 4-camera rig) served by OpenRunViewer, opened by headless
// Chromium (tests/support/headless_chromium.h), which reads what the page drew and writes
// a screenshot.
#include "orchestration/cli/view_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "common/body_model/builtin_model.h"
#include "common/io/calibration_io.h"
#include "common/io/io_error.h"
#include "common/io/keypoints3d_io.h"
#include "fusion/output/smpl_writer.h"
#include "orchestration/process/run_manifest.h"
#include "synthetic/rig.h"
#include "tests/support/headless_chromium.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
constexpr int kFrames = 20;

/// A person of the builtin model standing upright in a z-up world at (x, y), arms down.
FittedPerson StandingPerson(int id, double x, double y, int frame) {
  const BodyModel& model = BuiltinBodyModel();
  FittedPerson p;
  p.id = id;
  p.params.pose.col(0) << M_PI / 2, 0, 0;  // model y (up) to world z
  p.params.pose.col(16) << 0, 0, -1.2 + 0.3 * std::sin(frame / 3.0);  // left shoulder
  p.params.pose.col(17) << 0, 0, 1.2;                                 // right shoulder
  const double pelvis_height = model.RestJoints(p.params).col(0).y();
  // Global orientation turns about the pelvis: lift it back to its height above the floor.
  p.params.transl << x + 0.03 * frame, y - pelvis_height, pelvis_height;
  p.joints = model.Pose(p.params, false).joints;
  std::vector<ModelPoint> points = model.keypoints().body25;
  for (const auto* part : {&model.keypoints().left_hand, &model.keypoints().right_hand, &model.keypoints().face68})
    points.insert(points.end(), part->begin(), part->end());
  const Eigen::Matrix3Xd world = model.Points(p.params, points);
  for (Eigen::Index k = 0; k < world.cols(); ++k) p.keypoints.push_back(world.col(k).homogeneous());
  return p;
}

/// Writes the run folder: keypoints3d/, smpl/, calibration.json and inputs.json.
void WriteSyntheticRun(const fs::path& run) {
  CircularRigOptions rig;
  rig.camera_count = 4;
  SaveCalibration((run / "calibration.json").string(), MakeCircularRig(rig));
  for (int f = 0; f < kFrames; ++f) {
    const std::vector<FittedPerson> fits = {StandingPerson(0, -0.8, 0.3, f), StandingPerson(1, 0.6, -0.4, f)};
    std::vector<Skeleton3D> skeletons;
    for (const FittedPerson& fit : fits) {
      Skeleton3D s{fit.id, Eigen::Matrix4Xd(4, 25)};
      for (int j = 0; j < 25; ++j) s.joints.col(j) = fit.keypoints[j];
      skeletons.push_back(s);
    }
    WriteKeypoints3D((run / "keypoints3d" / Keypoints3DFileName(f)).string(), skeletons);
    WriteSmplFrame(run.string(), f, fits);
  }
  RunManifest manifest;
  manifest.calibration = (run / "calibration.json").string();
  manifest.fps = 25;
  manifest.frames = kFrames;
  WriteRunManifest(RunManifestPath(run.string()), manifest);
  // A `tcap process` summary (flat figures): the page's node table shows them.
  std::ofstream(run / "summary.json")
      << R"({"frames_per_second": 24.5, "association_p50_ms": 1.5, "cameras": [{"name": "0", "detect_p50_ms": 12.5}]})";
}

class ViewCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcap_view_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    WriteSyntheticRun(dir_ / "run");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_ / "run");  // the screenshot stays for a look
  }
  ViewArgs Args() const {
    ViewArgs args;
    args.run_dir = (dir_ / "run").string();
    args.address = "127.0.0.1:0";
    return args;
  }
  fs::path dir_;
};

TEST_F(ViewCommandTest, HeadlessChromiumDrawsThePeopleAndFramesAdvance) {
  if (!unit::HasChromium()) GTEST_SKIP() << "chromium is not installed (bash scripts/setup.sh --tests)";
  const std::unique_ptr<viewer::ViewerServer> server = OpenRunViewer(Args());
  // 10 s of page time: the page plays the run at 25 fps, asking for each frame once the
  // last arrived. Virtual time also runs while a reply is on its way, so how many frames
  // that is depends on the machine: at least a few.
  const fs::path screenshot = dir_ / "viewer.png";
  const std::string dom = unit::OpenInChromium(server->url(), screenshot, dir_ / "chromium", 10000);
  EXPECT_EQ(unit::BodyAttribute(dom, "people"), 2) << dom.substr(0, 2000);
  EXPECT_GE(unit::BodyAttribute(dom, "frames-drawn"), 3);  // frames advance
  // Playback loops over the run's frames, so the frame shown at the end may be any of them.
  EXPECT_GE(unit::BodyAttribute(dom, "frame"), 0);
  EXPECT_LT(unit::BodyAttribute(dom, "frame"), kFrames);
  EXPECT_NE(dom.find("<tr><td>0</td><td>12.5</td><td>24.5</td></tr>"), std::string::npos) << dom.substr(0, 3000);
  EXPECT_NE(dom.find("<tr><td>fusion</td><td>1.5</td><td>24.5</td></tr>"), std::string::npos);
  ASSERT_TRUE(fs::exists(screenshot));
  EXPECT_GT(fs::file_size(screenshot), 10000u);  // a drawn scene, not a blank page
  std::cout << "screenshot: " << screenshot.string() << std::endl;
}

TEST_F(ViewCommandTest, ARunWithoutManifestNeedsTheCalibration) {
  fs::remove(RunManifestPath((dir_ / "run").string()));
  try {
    OpenRunViewer(Args());
    FAIL() << "expected an IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("--calibration"), std::string::npos) << e.what();
  }
  ViewArgs args = Args();
  args.calibration = (dir_ / "run" / "calibration.json").string();
  EXPECT_NE(OpenRunViewer(args), nullptr);
}

TEST_F(ViewCommandTest, MissingThreeJsSaysHowToFetchIt) {
  ViewArgs args = Args();
  args.three_dir = (dir_ / "no_three").string();
  try {
    OpenRunViewer(args);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scripts/fetch_models.sh"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tcap
