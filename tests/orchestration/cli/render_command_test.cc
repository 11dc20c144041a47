// tcap render on a hand-made run folder: two 160 x 120 coded videos (their frames carry
// their numbers), a recording of the rig with skeletons and a face, keypoints3d, smpl
// frames of one built-in body and inputs.json with frame offsets.
#include "orchestration/cli/render_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "common/body_model/builtin_model.h"
#include "common/io/keypoints3d_io.h"
#include "orchestration/process/run_manifest.h"
#include "common/recording/recording_writer.h"
#include "fusion/output/smpl_writer.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using testing_capture::Decode;

constexpr int kFirstFrame = 2, kFrames = 6, kVideoFrames = 10, kPersonId = 0;

/// A 160 x 120 camera, f = 150, looking along +z from (x, 0, 0) (world = camera frame, shifted).
Camera SideCamera(const std::string& name, double x) {
  Eigen::Matrix3d K;
  K << 150, 0, 80, 0, 150, 60, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> pose = Eigen::Matrix<double, 3, 4>::Zero();
  pose.leftCols<3>().setIdentity();
  pose(0, 3) = -x;
  return Camera(name, K, pose, testing_capture::kWidth, testing_capture::kHeight);
}

/// The built-in body upright in the cameras' frame (y down), facing them, pelvis at `pelvis`.
BodyModelParams Facing(const Eigen::Vector3d& pelvis) {
  BodyModelParams params;
  params.pose.col(0) << M_PI, 0, 0;
  params.transl = pelvis - BuiltinBodyModel().Pose(params, false).joints.col(0);
  return params;
}

const Eigen::Vector3d kPelvis(0, 0.4, 4.0);

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("tcap_render_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    run_ = (dir_ / "run").string();
    cameras_ = {SideCamera("cam0", 0.0), SideCamera("cam1", 0.3)};
    for (int c = 0; c < 2; ++c)
      testing_capture::WriteVideo((dir_ / ("cam" + std::to_string(c) + ".avi")).string(), kVideoFrames, c);
    WriteResults();
    manifest_.calibration = (dir_ / "calibration.json").string();
    manifest_.fps = 10;
    manifest_.first_frame = kFirstFrame;
    manifest_.frames = kFrames;
    for (int c = 0; c < 2; ++c) {
      RunCameraInput input;
      input.name = cameras_[c].name();
      input.input = (dir_ / (input.name + ".avi")).string();
      input.kind = "video";
      input.offset = 1 - c;  // cam0's run frame f is its video frame f + 1, cam1's frame f
      input.frame_width = testing_capture::kWidth, input.frame_height = testing_capture::kHeight;
      manifest_.cameras.push_back(input);
    }
  }

  void WriteResults() {
    const BodyModel& model = BuiltinBodyModel();
    FittedPerson person;
    person.id = kPersonId;
    person.params = Facing(kPelvis);
    person.joints = model.Pose(person.params, false).joints;
    Skeleton3D skeleton;
    skeleton.id = kPersonId;
    skeleton.joints = Eigen::Matrix4Xd::Ones(4, 25);
    skeleton.joints.topRows<3>() = model.Points(person.params, model.keypoints().body25);
    RecordingWriterOptions options;
    options.sync_every_record = false;
    RecordingWriter recording(run_ + "/run.tcaprec", cameras_, Body25Layout(), options);
    PartObservation face;
    face.view = 0, face.person_id = kPersonId, face.part = BodyPart::kFace;
    face.keypoints = Eigen::Matrix3Xd::Ones(3, 68);
    for (int k = 0; k < 68; ++k) face.keypoints.col(k).head<2>() << 70 + k % 17, 40 + k / 17;
    for (int f = kFirstFrame; f < kFirstFrame + kFrames; ++f) {
      recording.Append(f, 0, 0, {skeleton});
      recording.AppendPartObservations(0, f, 0, 0, {face});
      WriteKeypoints3D(run_ + "/keypoints3d/" + Keypoints3DFileName(f), {skeleton});
      WriteSmplFrame(run_, f, {person});
    }
    recording.Close();
  }

  int Render(const RenderArgs& args) {
    WriteRunManifest(RunManifestPath(run_), manifest_);
    out_.str(""), err_.str("");
    return RunRender(args, out_, err_);
  }

  RenderArgs Args() const {
    RenderArgs args;
    args.run_dir = run_;
    args.out_dir = (dir_ / "render").string();
    args.scale = 1.0;
    args.sheet_frames = 3;
    return args;
  }

  /// The frames of the video `stem`.mp4 (or .avi, the writer's fallback); fails when neither exists.
  std::vector<cv::Mat> ReadVideo(const std::string& stem) const {
    std::string path = (dir_ / "render" / (stem + ".mp4")).string();
    if (!fs::exists(path)) path = (dir_ / "render" / (stem + ".avi")).string();
    EXPECT_TRUE(fs::exists(path)) << stem << ".mp4 / .avi not written";
    cv::VideoCapture capture(path);
    std::vector<cv::Mat> frames;
    for (cv::Mat frame; capture.read(frame);) frames.push_back(frame.clone());
    return frames;
  }

  fs::path dir_;
  std::string run_;
  std::vector<Camera> cameras_;
  RunManifest manifest_;
  std::ostringstream out_, err_;
};

TEST_F(RenderCommandTest, WritesCameraVideosMosaicAndContactSheet) {
  ASSERT_EQ(Render(Args()), 0) << err_.str();
  for (int c = 0; c < 2; ++c) {
    const std::vector<cv::Mat> frames = ReadVideo("cam" + std::to_string(c));
    ASSERT_EQ(frames.size(), static_cast<size_t>(kFrames)) << "cam" << c;
    for (int i = 0; i < kFrames; ++i) {
      EXPECT_EQ(frames[i].size(), cv::Size(160, 120));
      // The offset maps run frame first + i to video frame first + i + offset.
      EXPECT_EQ(Decode(frames[i]).first, kFirstFrame + i + manifest_.cameras[c].offset) << "cam" << c << " frame " << i;
    }
  }
  // The mesh of track 0 (red, BGR 64, 64, 255) over the pelvis; the noise elsewhere is grey.
  const cv::Mat frame = ReadVideo("cam0").front();
  Eigen::Vector2d pelvis;
  ASSERT_TRUE(cameras_[0].Project(kPelvis, &pelvis));
  const cv::Scalar on_body = cv::mean(frame(cv::Rect(static_cast<int>(pelvis.x()) - 3, static_cast<int>(pelvis.y()) - 3, 6, 6)));
  const cv::Scalar corner = cv::mean(frame(cv::Rect(140, 100, 20, 20)));
  EXPECT_GT(on_body[2] - on_body[0], 40) << on_body;
  EXPECT_LT(std::abs(corner[2] - corner[0]), 25) << corner;

  const std::vector<cv::Mat> mosaic = ReadVideo("mosaic");
  ASSERT_EQ(mosaic.size(), static_cast<size_t>(kFrames));
  EXPECT_EQ(mosaic[0].size(), cv::Size(320, 120));  // two tiles side by side, at full size
  const cv::Mat sheet = cv::imread((dir_ / "render" / "contact_sheet.png").string());
  ASSERT_FALSE(sheet.empty());
  EXPECT_EQ(sheet.size(), cv::Size(320, 360));  // three mosaic frames, one above the other
  EXPECT_NE(out_.str().find("mosaic"), std::string::npos) << out_.str();
}

TEST_F(RenderCommandTest, ReportsAVideoThatCannotBeOpenedAndRendersTheOthers) {
  manifest_.cameras[1].input = (dir_ / "missing.avi").string();
  ASSERT_EQ(Render(Args()), 0) << err_.str();
  EXPECT_NE(err_.str().find("camera cam1"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("missing.avi"), std::string::npos) << err_.str();
  EXPECT_EQ(ReadVideo("cam0").size(), static_cast<size_t>(kFrames));
  EXPECT_FALSE(fs::exists(dir_ / "render" / "cam1.mp4"));
  EXPECT_EQ(ReadVideo("mosaic").size(), static_cast<size_t>(kFrames));  // cam1's tile says so, blank
}

TEST_F(RenderCommandTest, FramesAVideoLacksAreBlackAndCounted) {
  manifest_.cameras[0].offset = 6;  // run frames 2..7 -> video frames 8..13 of 10
  ASSERT_EQ(Render(Args()), 0) << err_.str();
  EXPECT_NE(err_.str().find("camera cam0: 4 of 6 frames could not be read"), std::string::npos) << err_.str();
  EXPECT_EQ(ReadVideo("cam0").size(), static_cast<size_t>(kFrames));
}

TEST_F(RenderCommandTest, ScaleRuleResizesFramesToTheCalibration) {
  // cam1's video at twice the calibrated size, its frames resized to the calibration.
  testing_capture::WriteVideo((dir_ / "cam1_big.avi").string(), kVideoFrames, 1, {320, 240});
  manifest_.cameras[1].input = (dir_ / "cam1_big.avi").string();
  manifest_.cameras[1].size_rule = "scale";
  RenderArgs args = Args();
  args.scale = 0.5;
  ASSERT_EQ(Render(args), 0) << err_.str();
  EXPECT_EQ(ReadVideo("cam0").front().size(), cv::Size(80, 60));
  EXPECT_EQ(ReadVideo("cam1").front().size(), cv::Size(80, 60));
  manifest_.cameras[1].size_rule = "stretch";
  EXPECT_EQ(Render(args), 2);
  EXPECT_NE(err_.str().find("size_rule"), std::string::npos) << err_.str();
}

TEST_F(RenderCommandTest, MissingOrInconsistentInputsExitWith2NamingTheFile) {
  RenderArgs args = Args();
  args.run_dir = (dir_ / "nowhere").string();
  std::ostringstream out, err;
  EXPECT_EQ(RunRender(args, out, err), 2);
  EXPECT_NE(err.str().find("inputs.json not found"), std::string::npos) << err.str();

  manifest_.cameras[1].name = "other";
  EXPECT_EQ(Render(Args()), 2);
  EXPECT_NE(err_.str().find("'other'"), std::string::npos) << err_.str();

  manifest_.cameras[1].name = "cam1";
  fs::remove(run_ + "/run.tcaprec");
  EXPECT_EQ(Render(Args()), 2);
  EXPECT_NE(err_.str().find("run.tcaprec not found"), std::string::npos) << err_.str();
}

TEST_F(RenderCommandTest, WireAndNoMeshAndNoPerCameraVideos) {
  RenderArgs args = Args();
  args.mesh = "wire";
  args.per_camera = false;
  args.sheet_frames = 0;
  ASSERT_EQ(Render(args), 0) << err_.str();
  EXPECT_EQ(ReadVideo("mosaic").size(), static_cast<size_t>(kFrames));
  EXPECT_FALSE(fs::exists(dir_ / "render" / "cam0.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "render" / "contact_sheet.png"));
  args.mesh = "solid";
  EXPECT_EQ(Render(args), 2);
  EXPECT_NE(err_.str().find("--mesh"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace tcap
