// Real footage end to end (../shared/data/pose2sim-single: four phones, one person, a
// Qualisys calibration; cam01 and cam02 are 8 columns narrower than calibrated):
// `tcap process` with bodies, hands, faces and the fit, and the cluster on the same videos
// (recorded: frames taken whole, edges paced by fusion) giving the very same files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/io/keypoints3d_io.h"
#include "orchestration/process/run_manifest.h"
#include "common/recording/recording_reader.h"
#include "fusion/output/smpl_writer.h"
#include "orchestration/process/process_command.h"
#include "tests/support/io_test_util.h"
#include "tests/edge/camera/group_photo.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

const fs::path kFootage = fs::path(TCAP_SHARED_DIR) / "data/pose2sim-single";
constexpr int kFrames = 24;  // of 100: CI time

#define TCAP_SKIP_WITHOUT_FOOTAGE()                                                                   \
  do {                                                                                                \
    if (!fs::is_directory(kFootage)) GTEST_SKIP() << kFootage << " absent";                           \
    if (!fs::is_directory(testing_camera::ModelDir())) GTEST_SKIP() << "no models: run tcap models import"; \
  } while (0)

ProcessArgs FootageArgs(const std::string& out) {
  ProcessArgs args;
  args.calibration = (kFootage / "calibration/Calib.qca.txt").string();
  args.inputs = {(kFootage / "videos").string()};
  args.out = out;
  args.frames = kFrames;
  args.detectors.models = testing_camera::ModelDir();
  args.report = false;
  return args;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One run (ctest runs every test in a process of its own: one run, one test) checked for
// what it found and, through its quality report, for how consistent that is.
TEST(RealFootage, ProcessFindsTheSubjectInEveryFrameConsistentInEveryCamera) {
  TCAP_SKIP_WITHOUT_FOOTAGE();
  testing_io::ScratchDir dir;
  ProcessArgs args = FootageArgs(dir.Path("run"));
  args.report = true;
  std::ostringstream out_stream, err_stream;
  ASSERT_EQ(RunProcess(args, out_stream, err_stream), 0) << err_stream.str();
  const std::string out = out_stream.str(), err = err_stream.str();
  // No camera dropped: the narrower ones are crops of the calibrated sensor, said on the log.
  const RunManifest manifest = ReadRunManifest(RunManifestPath(dir.Path("run")));
  ASSERT_EQ(manifest.cameras.size(), 4u);
  EXPECT_EQ(manifest.cameras[0].size_rule, "crop");
  EXPECT_EQ(manifest.cameras[0].frame_width, 1080);
  EXPECT_EQ(manifest.cameras[1].size_rule, "crop");
  EXPECT_EQ(manifest.cameras[2].size_rule, "exact");
  EXPECT_EQ(manifest.frames, kFrames);
  EXPECT_NEAR(manifest.fps, 60, 0.5);
  EXPECT_THAT(err, ::testing::HasSubstr("8 fewer columns"));
  // The subject: one id in at least 98 % of the frames.
  const auto frames = ReadKeypoints3DFolder(dir.Path("run/keypoints3d"), kFrames);
  std::map<int, int> frames_of_id;
  for (const auto& people : frames)
    for (const Skeleton3D& p : people) ++frames_of_id[p.id];
  int most = 0;
  for (const auto& [id, n] : frames_of_id) most = std::max(most, n);
  EXPECT_GE(most, static_cast<int>(0.98 * kFrames));
  // Every camera contributed detections and parts to the recording; every frame was fitted.
  const RecordingReader recording(dir.Path("run/run.tcaprec"));
  ASSERT_EQ(recording.cameras().size(), 4u);
  std::vector<int> parts_per_view(4, 0);
  for (const FrameParts& frame : recording.PartsByFrame())
    for (size_t c = 0; c < frame.size(); ++c) parts_per_view[c] += static_cast<int>(frame[c].size());
  for (int c = 0; c < 4; ++c) EXPECT_GT(parts_per_view[c], kFrames / 2) << "camera " << c;
  for (int f = 0; f < kFrames; ++f) {
    const std::vector<FittedPerson> fitted = ReadSmplFrame(SmplFramePath(dir.Path("run"), f));
    EXPECT_EQ(fitted.size(), frames[f].size()) << "frame " << f;
  }
  EXPECT_THAT(out, ::testing::HasSubstr("tcap process: run: frames 24,"));
  EXPECT_THAT(out, ::testing::HasSubstr("frames_per_second"));
  // Its quality report, without ground truth: the skeletons reproject onto the 2D
  // detections of every camera (MoveNet at 256 px on 1920-row frames: a cell of the
  // network's heatmap is 30 px), limb lengths hold, hands and the face are observed.
  const nlohmann::json report = nlohmann::json::parse(Slurp(dir.Path("run/report/quality.json")));
  const nlohmann::json& summary = report.at("summary");
  EXPECT_GE(summary.at("main_id_fraction").get<double>(), 0.98);
  EXPECT_LT(summary.at("reprojection_median_px").get<double>(), 16.0);
  EXPECT_GT(summary.at("reprojection_match_rate").get<double>(), 0.95);
  for (const auto& camera : report.at("reprojection").at("cameras"))
    EXPECT_LT(camera.at("all").at("median_px").get<double>(), 20.0) << camera.at("camera");
  EXPECT_LT(summary.at("median_body_bone_cv").get<double>(), 0.08);
  EXPECT_GT(summary.at("parts").at("face").at("rate").get<double>(), 0.9);
  EXPECT_GT(summary.at("parts").at("left_hand").at("rate").get<double>(), 0.5);
  EXPECT_GT(summary.at("parts").at("right_hand").at("rate").get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(dir.Path("run/report/reprojection.png")));
}

// The cluster at the videos' own 60 fps with default settings: recorded, so no view is
// late however slow the edges are, and the same keypoints and bodies as tcap process.
TEST(RealFootage, TheClusterOnTheSameVideosGivesTheSameFilesAsProcess) {
  TCAP_SKIP_WITHOUT_FOOTAGE();
  testing_io::ScratchDir dir;
  std::ostringstream out, err;
  ProcessArgs args = FootageArgs(dir.Path("process"));
  args.frames = 12;
  ASSERT_EQ(RunProcess(args, out, err), 0) << err.str();
  std::ofstream config(dir.Path("rig.yaml"));
  config << "name: footage\nfps: 60\nrig: {calibration: " << args.calibration << "}\nparts: pipelined\nfit: true\n"
         << "detectors: {models: " << args.detectors.models << "}\nfusion: {metrics: \"\"}\n"
         << "dds: {domain: 37, config: loopback}\ncameras:\n";
  for (const char* cam : {"cam01", "cam02", "cam03", "cam04"})
    config << "  - {id: " << cam << ", source: {video: " << (kFootage / "videos" / (std::string(cam) + ".mp4")).string()
           << "}}\n";
  config.close();
  const std::string command = std::string(TCAP_BIN_DIR) + "/tcap cluster --config " + dir.Path("rig.yaml") +
                              " --out " + dir.Path("cluster") + " --frames 12 > " + dir.Path("cluster.log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << Slurp(dir.Path("cluster.log"));
  for (int f = 0; f < 12; ++f) {
    const std::string name = Keypoints3DFileName(f);
    EXPECT_EQ(Slurp(dir.Path("cluster/keypoints3d/" + name)), Slurp(dir.Path("process/keypoints3d/" + name)))
        << "frame " << f;
    EXPECT_EQ(Slurp(SmplFramePath(dir.Path("cluster"), f)), Slurp(SmplFramePath(dir.Path("process"), f)))
        << "frame " << f;
  }
  const std::string summary = Slurp(dir.Path("cluster/fusion_summary.json"));
  EXPECT_THAT(summary, ::testing::HasSubstr("\"views_missing\": 0"));
  EXPECT_THAT(summary, ::testing::HasSubstr("\"recorded\": true"));
}

}  // namespace
}  // namespace tcap
