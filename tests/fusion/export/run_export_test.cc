#include "fusion/export/run_export.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/body_model/builtin_model.h"
#include "common/io/io_error.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap::exporter {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testing_io::ReadText;
using testing_io::ScratchDir;

/// The y of Spine's OFFSET in a BVH text.
double SpineOffsetY(const std::string& text) {
  std::istringstream in(text.substr(text.find("JOINT Spine")));
  std::string token;
  double x = 0, y = 0;
  in >> token >> token >> token >> token >> x >> y;  // JOINT Spine { OFFSET x y
  return y;
}

RunExportOptions Options(const ScratchDir& dir, ExportFormat format) {
  RunExportOptions o;
  o.run_dir = dir.Path("run");
  o.format = format;
  o.fps = 30.0;
  return o;
}

TEST(RunExport, WritesOneFilePerPersonInRunExport) {
  ScratchDir dir;
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 10, .frames_without_fit = {3}, .frames_absent = {9}});
  const std::vector<ExportedFile> bvh = ExportRun(BuiltinBodyModel(), Options(dir, ExportFormat::kBvh));
  ASSERT_EQ(bvh.size(), 2u);
  EXPECT_EQ(bvh[0].path, dir.Path("run/export/person_0.bvh"));
  EXPECT_EQ(bvh[1].path, dir.Path("run/export/person_1.bvh"));
  EXPECT_EQ(bvh[0].frames, 9);  // absent in its last frame
  EXPECT_EQ(bvh[0].channels, 52);
  EXPECT_EQ(bvh[0].fitted_frames, 8);
  EXPECT_EQ(bvh[0].skeleton_frames, 1);
  EXPECT_EQ(bvh[1].fitted_frames, 10);
  EXPECT_THAT(ReadText(bvh[1].path), HasSubstr("Frames: 10\nFrame Time: 0.03333333\n"));

  RunExportOptions trc = Options(dir, ExportFormat::kTrc);
  trc.person = 1;
  trc.out_dir = dir.Path("elsewhere");
  trc.units_per_metre = 100.0;
  const std::vector<ExportedFile> files = ExportRun(BuiltinBodyModel(), trc);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].path, dir.Path("elsewhere/person_1.trc"));
  EXPECT_EQ(files[0].channels, 25);
  EXPECT_THAT(ReadText(files[0].path), HasSubstr("30\t30\t10\t25\tcm\t30\t1\t10\n"));
}

TEST(RunExport, CentimetresForBvhAndMetresForTrcByDefault) {
  ScratchDir dir;
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 2});
  RunExportOptions o = Options(dir, ExportFormat::kBvh);
  o.person = 0;
  const std::string cm = ReadText(ExportRun(BuiltinBodyModel(), o)[0].path);
  o.units_per_metre = 1.0;
  const std::string m = ReadText(ExportRun(BuiltinBodyModel(), o)[0].path);
  EXPECT_NEAR(SpineOffsetY(cm), 100 * SpineOffsetY(m), 1e-3);
  EXPECT_GT(SpineOffsetY(m), 0.03) << "spine1 is above the pelvis (y up)";
  EXPECT_THAT(ReadText(ExportRun(BuiltinBodyModel(), Options(dir, ExportFormat::kTrc))[0].path), HasSubstr("\tm\t"));
}

TEST(RunExport, BadRequestsSayWhatIsWrong) {
  ScratchDir dir;
  EXPECT_THAT([&] { ExportRun(BuiltinBodyModel(), Options(dir, ExportFormat::kBvh)); },
              ThrowsMessage<IoError>(HasSubstr("no such run folder")));
  std::filesystem::create_directories(dir.Path("run"));
  EXPECT_THAT([&] { ExportRun(BuiltinBodyModel(), Options(dir, ExportFormat::kBvh)); },
              ThrowsMessage<IoError>(HasSubstr("neither keypoints3d/ nor smpl/")));
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 2});
  RunExportOptions o = Options(dir, ExportFormat::kBvh);
  o.person = 7;
  EXPECT_THAT([&] { ExportRun(BuiltinBodyModel(), o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no person 7 (the run has 0, 1)")));
  o.person = -1;
  o.fps = 0;
  EXPECT_THAT([&] { ExportRun(BuiltinBodyModel(), o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("RunExportOptions.fps")));
  o.fps = 30;
  o.format = ExportFormat::kGlb;
  o.units_per_metre = 100;
  EXPECT_THAT([&] { ExportRun(BuiltinBodyModel(), o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("glb files are in metres")));
  EXPECT_EQ(ParseExportFormat("BVH"), ExportFormat::kBvh);
  EXPECT_EQ(ParseExportFormat("glb"), ExportFormat::kGlb);
  EXPECT_EQ(ParseExportFormat("FBX"), ExportFormat::kFbx);
  EXPECT_THAT([] { ParseExportFormat("c3d"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("expected bvh, trc, glb or fbx")));
}

}  // namespace
}  // namespace tcap::exporter
