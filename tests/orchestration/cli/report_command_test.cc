// `tcap report`: a run folder (recording + inputs.json) written here, reported, and the
// JSON, plots and messages checked; broken run folders exit 2 with a message.
#include "orchestration/cli/report_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "orchestration/process/run_manifest.h"
#include "common/recording/recording_writer.h"
#include "tests/fusion/quality/quality_test_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using quality::testing::ProjectedDetections;
using quality::testing::Rig3;
using quality::testing::StandingPerson;

constexpr int kFrames = 30;

fs::path ScratchRun(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tcap_report_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ReportArgs Args(const fs::path& run_dir) {
  ReportArgs args;
  args.run_dir = run_dir.string();
  return args;
}

std::int64_t CaptureNs(std::int64_t frame) { return 1'700'000'000'000'000'000 + frame * 40'000'000; }  // 25 fps

PartObservation Hand(int view, int person) {
  PartObservation p;
  p.view = view;
  p.person_id = person;
  p.part = BodyPart::kLeftHand;
  p.keypoints = Eigen::Matrix3Xd::Zero(3, BodyPartKeypointCount(BodyPart::kLeftHand));
  return p;
}

/// A run of one walking person (id 3) seen by three cameras whose detections are 3-4-5 px
/// off; person 3 is missing at frame 10; its left hand is seen by camera 0 in even frames (14 of its 29).
void WriteRun(const fs::path& dir, bool manifest) {
  const std::vector<Camera> cameras = Rig3();
  const SkeletonLayout& layout = Body25Layout();
  RecordingWriter writer((dir / "run.tcaprec").string(), cameras, layout, {.sync_every_record = false});
  for (int f = 0; f < kFrames; ++f) {
    std::vector<Skeleton3D> people;
    if (f != 10) people.push_back(StandingPerson(3, 0.02 * f, 0.0));
    const FrameDetections views = ProjectedDetections(cameras, layout, people, {{3, 4}, {3, 4}, {3, 4}});
    for (int c = 0; c < 3; ++c) {
      writer.Append(c, f, CaptureNs(f), CaptureNs(f) + 1000, views[c]);
      std::vector<PartObservation> parts;
      if (c == 0 && f % 2 == 0 && f != 10) parts.push_back(Hand(0, 3));
      writer.AppendPartObservations(c, f, CaptureNs(f), CaptureNs(f) + 1000, parts);
    }
    writer.Append(f, CaptureNs(f), CaptureNs(f) + 2000, people);
  }
  writer.Close();
  if (!manifest) return;
  RunManifest m;
  m.fps = 30.0;  // differs from the capture times on purpose: the manifest wins
  m.frames = kFrames;
  for (const Camera& c : cameras) m.cameras.push_back({c.name(), "/videos/" + c.name() + ".mp4", "video"});
  WriteRunManifest(RunManifestPath(dir.string()), m);
}

TEST(ReportCommand, WritesJsonPlotsAndOneSummaryLine) {
  const fs::path dir = ScratchRun("full");
  WriteRun(dir, true);
  std::ostringstream out, err;
  ASSERT_EQ(RunReport(Args(dir), out, err), 0) << err.str();
  std::ifstream file(dir / "report" / "quality.json");
  ASSERT_TRUE(file) << "no report/quality.json";
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 30.0);
  EXPECT_EQ(j["frames"]["count"], kFrames);
  EXPECT_EQ(j["frames"]["main_id"], 3);
  EXPECT_NEAR(j["summary"]["main_id_fraction"].get<double>(), 29.0 / 30.0, 1e-12);
  EXPECT_NEAR(j["summary"]["reprojection_median_px"].get<double>(), 5.0, 1e-6);
  EXPECT_NEAR(j["summary"]["median_bone_cv"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["summary"]["parts"]["left_hand"]["rate"].get<double>(), 14.0 / 29.0, 1e-12);
  EXPECT_EQ(j["people"][0]["runs"], nlohmann::json::parse("[[0, 9], [11, 29]]"));
  for (const char* png : {"reprojection.png", "bones.png", "timeline.png", "jitter.png"}) {
    const cv::Mat image = cv::imread((dir / "report" / png).string());
    EXPECT_FALSE(image.empty()) << png << " does not decode";
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("(inputs.json)"), std::string::npos) << text;
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last.rfind("quality: 1 people", 0), 0u) << last;
  EXPECT_NE(last.find("main id 3 in 96.7% of 30 frames"), std::string::npos) << last;
  EXPECT_NE(last.find("hands L 48%"), std::string::npos) << last;
}

TEST(ReportCommand, FrameRateFromCaptureTimesAndChosenOutputs) {
  const fs::path dir = ScratchRun("no_manifest");
  WriteRun(dir, false);
  std::ostringstream out, err;
  ReportArgs args = Args(dir);
  args.json = (dir / "q.json").string();
  args.plots = (dir / "png").string();
  ASSERT_EQ(RunReport(args, out, err), 0) << err.str();
  std::ifstream file(dir / "q.json");
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_NEAR(j["fps"].get<double>(), 25.0, 1e-9);
  EXPECT_TRUE(fs::exists(dir / "png" / "timeline.png"));
  EXPECT_NE(out.str().find("(capture times)"), std::string::npos);
  args.fps = 50;
  ASSERT_EQ(RunReport(args, out, err), 0) << err.str();
  std::ifstream again(dir / "q.json");
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(again)["fps"].get<double>(), 50.0);
}

TEST(ReportCommand, BrokenRunFoldersExitTwoWithAMessage) {
  std::ostringstream out, err;
  EXPECT_EQ(RunReport(Args("/nonexistent/run"), out, err), 2);
  EXPECT_NE(err.str().find("no such run folder"), std::string::npos) << err.str();

  const fs::path empty = ScratchRun("empty");
  err.str("");
  EXPECT_EQ(RunReport(Args(empty), out, err), 2);
  EXPECT_NE(err.str().find("run.tcaprec: missing"), std::string::npos) << err.str();

  const fs::path garbage = ScratchRun("garbage");
  std::ofstream(garbage / "run.tcaprec") << "this is not a recording";
  err.str("");
  EXPECT_EQ(RunReport(Args(garbage), out, err), 2);
  EXPECT_NE(err.str().find("run.tcaprec"), std::string::npos) << err.str();

  const fs::path bad_manifest = ScratchRun("bad_manifest");
  WriteRun(bad_manifest, false);
  std::ofstream(bad_manifest / "inputs.json") << "{\"fps\": ";
  err.str("");
  EXPECT_EQ(RunReport(Args(bad_manifest), out, err), 2);
  EXPECT_NE(err.str().find("inputs.json"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace tcap
