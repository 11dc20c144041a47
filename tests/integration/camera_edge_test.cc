// An edge running the MoveNet body backend on a camera's frames (an image folder with a
// damaged and a wrong-size frame) and fusion nodes over DDS on loopback, in a domain of
// this test alone: fusion with layout COCO17 takes the detections; one left at BODY25
// rejects them as malformed (a rig whose fusion layout does not match its edges).
#include <gtest/gtest.h>
#include <unistd.h>

#include <sstream>
#include <thread>

#include "common/dds/config.h"
#include "edge/camera/camera_detection_source.h"
#include "edge/capture/image_sequence_source.h"
#include "edge/node/edge_node.h"
#include "fusion/node/fusion_node.h"
#include "tests/edge/camera/group_photo.h"

namespace tcap {
namespace {

using namespace testing_camera;

TEST(CameraEdge, PublishesCoco17DetectionsOfRealFramesAndSkipsTheBadOnes) {
  TCAP_SKIP_WITHOUT_MODELS();
  const cv::Mat photo = GroupPhoto();
  ASSERT_FALSE(photo.empty());
  const auto dir = TempDir("tcap_camera_edge");
  WriteImagesWithBadFrames(dir, photo);

  dds::ParticipantOptions po;
  // 140..149 (shared with the feedback cluster test, which never runs beside it): not the
  // billboard tests' 150..159, which run next to these and would count their COCO17 samples.
  po.domain_id = 140 + getpid() % 10;
  po.config = dds::LoopbackConfigXml();
  const Camera camera = Calibrated();
  // Association needs two views: a second camera of the rig that sends nothing.
  Eigen::Matrix<double, 3, 4> beside = Eigen::Matrix<double, 3, 4>::Zero();
  beside.leftCols<3>().setIdentity();
  beside(0, 3) = -1;
  const std::vector<Camera> rig = {camera, Camera("cam1", camera.K(), beside, camera.width(), camera.height())};
  auto fusion_options = [&](const std::string& layout, const std::string& node_id) {
    FusionNodeOptions o;
    o.node_id = node_id;
    o.layout = layout;
    o.idle_timeout_s = 3;
    o.assembly.deadline_ms = 500;
    o.dds = po;
    return o;
  };
  FusionNode coco(fusion_options("COCO17", "fusion-coco"), rig);
  FusionNode body25(fusion_options("BODY25", "fusion-body25"), rig);
  std::atomic<bool> stop{false};
  FusionRunSummary coco_summary, body25_summary;
  std::thread coco_thread([&] { coco_summary = coco.Run(stop); });
  std::thread body25_thread([&] { body25_summary = body25.Run(stop); });

  MoveNetBodyOptions body;
  body.model_dir = ModelDir();
  std::ostringstream log;
  auto source = std::make_unique<CameraDetectionSource>(std::make_unique<ImageSequenceSource>(dir.string()),
                                                        std::make_unique<MoveNetBodyDetector>(body), camera, log);
  EdgeNodeOptions options;
  options.dds = po;
  options.fps = 10;
  options.linger_s = 3;
  EdgeNode edge(options, camera, std::move(source), nullptr);
  const EdgeRunSummary s = edge.Run(stop);
  coco_thread.join();
  body25_thread.join();

  EXPECT_EQ(s.published, 3);  // frames 0, 1 and 4
  EXPECT_EQ(s.frames_failed, 1);
  EXPECT_EQ(s.frames_wrong_size, 1);
  EXPECT_GT(s.detect_p50_ms, 0);
  EXPECT_NE(log.str().find("skipping frame 2"), std::string::npos) << log.str();
  ASSERT_EQ(coco_summary.cameras.size(), 2u);
  EXPECT_EQ(coco_summary.malformed, 0);
  EXPECT_EQ(coco_summary.cameras[0].received, 3);
  EXPECT_EQ(body25_summary.malformed, 3);
  EXPECT_EQ(body25_summary.cameras[0].received, 0);
}

TEST(CameraEdge, FusionRefusesAnUnknownLayoutAndFittingOtherThanBody25) {
  FusionNodeOptions o;
  o.layout = "OPENPOSE";
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.layout = "COCO17";
  o.fit = true;
  o.out = "/tmp/unused";
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.fit = false;
  EXPECT_NO_THROW(o.Validate());
}

}  // namespace
}  // namespace tcap
