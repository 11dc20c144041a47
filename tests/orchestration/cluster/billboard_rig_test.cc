// The real-camera path end to end, with real networks: four camera edges running MoveNet on
// their frames and a fusion node associating and triangulating them, over DDS on loopback.
// No multi-view footage of real people exists here, so the rig looks at a billboard: the
// group photo of samples.jpg printed life-size (2.8 mm a pixel, people about 1.7 m tall)
// on the plane z = 0, each view rendered through its own calibration (a homography). Every
// person then lies in that plane, which makes the 3D result checkable: the triangulated
// joints must lie on it, at human proportions, and project back onto the photo's people.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include "common/dds/config.h"
#include "common/recording/recording_reader.h"
#include "edge/camera/camera_detection_source.h"
#include "edge/camera/camera_part_source.h"
#include "edge/capture/image_sequence_source.h"
#include "edge/node/edge_node.h"
#include "fusion/node/fusion_node.h"
#include "tests/edge/camera/group_photo.h"

namespace tcap {
namespace {

using namespace testing_camera;

constexpr double kMetresPerPixel = 0.0028;  // of the 1280 x 962 photo
constexpr int kViews = 4, kFrames = 4;

// Photo pixel -> the billboard plane (x right, y down, z = 0; metres, centred).
Eigen::Matrix3d PlaneFromPhoto(const cv::Size& photo) {
  Eigen::Matrix3d m;
  m << kMetresPerPixel, 0, -kMetresPerPixel * photo.width / 2, 0, kMetresPerPixel, -kMetresPerPixel * photo.height / 2,
      0, 0, 1;
  return m;
}

// Camera `i` of the rig: 3 m from the billboard's centre, turned by -27..27 degrees about
// the vertical, looking at the centre, 640 x 480 with a focal length of 500 px.
Camera RigCamera(int i) {
  const double yaw = (-27.0 + 18.0 * i) * M_PI / 180.0;
  // Heights differ by up to 1.8 m: with the cameras on one horizontal line the epipolar
  // lines would run along the photo's row of people, and association could not tell them apart.
  const double height[] = {-0.9, 0.6, -0.5, 0.9};
  const Eigen::Vector3d centre(3.0 * std::sin(yaw), height[i], -3.0 * std::cos(yaw));
  Eigen::Matrix3d R;  // rows: the camera's x (right), y (down), z (forward) in the world
  const Eigen::Vector3d z = -centre.normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  R.row(0) = x.transpose();
  R.row(1) = z.cross(x).transpose();
  R.row(2) = z.transpose();
  Eigen::Matrix<double, 3, 4> cam_from_world;
  cam_from_world << R, -R * centre;
  return Camera("cam" + std::to_string(i), Calibrated().K(), cam_from_world, kFrame.width, kFrame.height);
}

// The view of camera `camera` on the billboard (grey around it).
cv::Mat RenderView(const cv::Mat& photo, const Camera& camera) {
  Eigen::Matrix<double, 3, 3> plane_to_camera;  // columns r1, r2, t of cam_from_world
  plane_to_camera << camera.cam_from_world().col(0), camera.cam_from_world().col(1), camera.cam_from_world().col(3);
  const Eigen::Matrix3d H = camera.K() * plane_to_camera * PlaneFromPhoto(photo.size());
  cv::Mat h(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h.at<double>(r, c) = H(r, c);
  cv::Mat view;
  cv::warpPerspective(photo, view, h, kFrame, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(128));
  return view;
}

// What one run of the rig gave.
struct RigRun {
  std::vector<EdgeRunSummary> edges;
  std::vector<std::string> edge_logs;
  FusionRunSummary fusion;
  std::string recording;
  std::filesystem::path out;
};

class BillboardRig : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(ModelDir()) || !std::filesystem::is_directory(Assets()))
      GTEST_SKIP() << "no imported models or sample photos: run scripts/fetch_models.sh and tcap models import";
    const cv::Mat samples = cv::imread((Assets() / "samples.jpg").string());
    ASSERT_FALSE(samples.empty());
    photo_ = samples(cv::Rect(0, 196, 1280, 962)).clone();
    dir_ = TempDir("tcap_billboard_rig_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    for (int i = 0; i < kViews; ++i) {
      rig_.push_back(RigCamera(i));
      const cv::Mat view = RenderView(photo_, rig_.back());
      const auto folder = dir_ / rig_.back().name();
      std::filesystem::create_directories(folder);
      for (int f = 0; f < kFrames; ++f)
        ASSERT_TRUE(cv::imwrite((folder / ("frame_" + std::to_string(f) + ".png")).string(), view));
      cv::imwrite((dir_ / (rig_.back().name() + ".png")).string(), view);  // to look at
    }
    std::cout << "views: " << dir_.string() << "/cam*.png\n";
  }

  // Four camera edges (MoveNet 384x640 in `layout`, with the real hand and face backends
  // when `parts` is not off) and a fusion node (fitting with `fit`), over DDS on loopback.
  // `recorded`: under flow control, as `tcap cluster run` runs image folders (the edges
  // advance on fusion's acknowledgements, so frame t's parts always have frame t - 1's
  // skeletons); otherwise live at `fps`.
  RigRun Run(const std::string& layout, PartMode parts, bool fit, bool recorded, double fps) {
    dds::ParticipantOptions po;
    // 150..159, the two layouts' runs on different ones, so that the two tests of this
    // file, run side by side, never hear each other.
    po.domain_id = 150 + (getpid() % 5) * 2 + (layout == "BODY25" ? 1 : 0);
    po.config = dds::LoopbackConfigXml();
    RigRun run;
    run.recording = (dir_ / "run.tcaprec").string();
    run.out = dir_ / "out";
    FusionNodeOptions fo;
    fo.layout = layout;
    fo.idle_timeout_s = 6;
    fo.assembly.deadline_ms = 3000;  // four edges share two cores
    fo.record = run.recording;
    fo.dds = po;
    fo.fit = fit;
    fo.recorded = recorded;
    fo.expected_frames = kFrames;  // recorded: no idle wait of assembly.stall_ms at the end
    fo.expect_parts = recorded && fit && parts != PartMode::kOff;
    if (fit) fo.out = run.out.string();
    FusionNode fusion(fo, rig_);
    std::atomic<bool> stop{false};
    std::thread fusion_thread([&] { run.fusion = fusion.Run(stop); });

    std::vector<std::thread> edges;
    run.edges.resize(kViews);
    std::vector<std::ostringstream> logs(kViews);
    for (int i = 0; i < kViews; ++i) {
      edges.emplace_back([&, i] {
        MoveNetBodyOptions body;
        body.model_dir = ModelDir();
        body.model = "movenet-multipose-384x640";  // the people are about 250 px tall: 256 misses most
        body.layout = layout;
        auto source = std::make_unique<CameraDetectionSource>(
            std::make_unique<ImageSequenceSource>((dir_ / rig_[i].name()).string()),
            std::make_unique<MoveNetBodyDetector>(body), rig_[i], logs[i]);
        std::unique_ptr<PartSource> part_source;
        if (parts != PartMode::kOff) {
          CameraPartOptions po;
          po.hand.model_dir = ModelDir();
          po.hand.hands = "lite";
          part_source = std::make_unique<CameraPartSource>(*source, i, po);
        }
        EdgeNodeOptions eo;
        eo.camera_index = i;
        eo.dds = po;
        eo.fps = fps;
        eo.paced = recorded;
        // Live, four edges share two cores: detection runs behind the frame rate, and every
        // frame must still go out (the overload policy would skip the frames fallen behind).
        eo.max_lag_ms = 60000;
        eo.linger_s = 3;
        eo.parts = parts;
        EdgeNode edge(eo, rig_[i], std::move(source), std::move(part_source));
        run.edges[i] = edge.Run(stop);
      });
    }
    for (std::thread& t : edges) t.join();
    fusion_thread.join();
    for (const std::ostringstream& l : logs) run.edge_logs.push_back(l.str());
    return run;
  }

  // Checks that the last frame's people lie on the billboard, at human proportions, on the
  // photo; returns how many there are.
  int CheckPeopleOnThePlane(const RigRun& run) {
    const std::vector<RecordedSkeletons> outputs = RecordingReader(run.recording).Skeletons();
    if (outputs.empty()) {
      ADD_FAILURE() << "fusion published nothing";
      return 0;
    }
    const std::vector<Skeleton3D>& people = outputs.back().people;
    const Eigen::Matrix3d photo_from_plane = PlaneFromPhoto(photo_.size()).inverse();
    for (const Skeleton3D& person : people) {
      SCOPED_TRACE("person " + std::to_string(person.id));
      std::vector<double> off_plane;
      double top = 1e9, bottom = -1e9;
      for (int j = 0; j < person.joints.cols(); ++j) {
        if (person.joints(3, j) <= 0) continue;
        off_plane.push_back(std::abs(person.joints(2, j)));
        top = std::min(top, person.joints(1, j));
        bottom = std::max(bottom, person.joints(1, j));
        const Eigen::Vector3d p = photo_from_plane * Eigen::Vector3d(person.joints(0, j), person.joints(1, j), 1);
        EXPECT_TRUE(p.x() >= 0 && p.x() < photo_.cols && p.y() >= 0 && p.y() < photo_.rows)
            << "joint " << j << " projects off the photo";
      }
      if (off_plane.size() < 8) {
        ADD_FAILURE() << off_plane.size() << " joints";
        continue;
      }
      std::sort(off_plane.begin(), off_plane.end());
      const double median = off_plane[off_plane.size() / 2], worst = off_plane.back();
      std::cout << "person " << person.id << ": " << off_plane.size() << " joints, " << 1000 * median
                << " mm off the plane (median), " << 1000 * worst << " mm (worst), " << bottom - top
                << " m from the highest joint to the lowest\n";
      // MoveNet's keypoints differ by a few pixels between views (a few cm at 3 m).
      EXPECT_LT(median, 0.08) << "the triangulated joints must lie on the billboard";
      EXPECT_LT(worst, 0.3) << "a joint far off the plane is a wrong match between views";
      EXPECT_GT(bottom - top, 0.8);
      EXPECT_LT(bottom - top, 2.0);
    }
    return static_cast<int>(people.size());
  }

  cv::Mat photo_;
  std::filesystem::path dir_;
  std::vector<Camera> rig_;
};

TEST_F(BillboardRig, FourCameraEdgesAndFusionTriangulateThePeopleOnThePlane) {
  const RigRun run = Run("COCO17", PartMode::kOff, false, false, 2);
  for (int i = 0; i < kViews; ++i) EXPECT_EQ(run.edges[i].published, kFrames) << run.edge_logs[i];
  EXPECT_EQ(run.fusion.malformed, 0);
  EXPECT_EQ(run.fusion.complete_frames, kFrames);
  EXPECT_GE(CheckPeopleOnThePlane(run), 3) << "the group photo's front row, seen by all four views";
}

TEST_F(BillboardRig, HandsFacesAndTheTwoStageFitRunOnRealFrames) {
  const RigRun run = Run("BODY25", PartMode::kPipelined, true, true, 1);
  for (int i = 0; i < kViews; ++i) {
    EXPECT_EQ(run.edges[i].published, kFrames) << run.edge_logs[i];
    // Frame 0 has no frame -1 to be bootstrapped from; every later frame is.
    EXPECT_EQ(run.edges[i].frames_bootstrapped, kFrames - 1) << run.edge_logs[i];
    EXPECT_GT(run.edges[i].parts_published, 0) << run.edge_logs[i];
  }
  EXPECT_EQ(run.fusion.malformed + run.fusion.parts_malformed, 0);
  EXPECT_GE(CheckPeopleOnThePlane(run), 3);
  std::cout << "parts received " << run.fusion.parts_received << ", SMPL-X frames " << run.fusion.smpl_frames
            << ", bodies " << run.fusion.fitted_bodies << ", hand views " << run.fusion.fit_hand_views
            << ", face views " << run.fusion.fit_face_views << ", fit p50 " << run.fusion.fit_p50_ms << " ms\n";
  EXPECT_GT(run.fusion.parts_received, 0);
  EXPECT_EQ(run.fusion.fit_failures, 0);
  EXPECT_GE(run.fusion.smpl_frames, kFrames - 1);
  EXPECT_GE(run.fusion.fitted_bodies, 3 * run.fusion.smpl_frames);
  EXPECT_GT(run.fusion.fit_face_views, 0) << "dlib's faces on the real frames reach the fit";
  EXPECT_GT(run.fusion.fit_hand_views, 0) << "the palm and landmark networks' hands reach the fit";
  EXPECT_TRUE(std::filesystem::exists(run.out / "smpl" / "000003.json"));
}

}  // namespace
}  // namespace tcap
