#include "orchestration/cli/export_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "orchestration/process/run_manifest.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;
using testing_io::ReadText;
using testing_io::ScratchDir;

/// The arguments of `tcap export --in run_dir --format format [--fps fps]`.
ExportArgs Args(const std::string& run_dir, const std::string& format, double fps = 0) {
  ExportArgs args;
  args.run_dir = run_dir;
  args.format = format;
  args.fps = fps;
  return args;
}

/// A synthetic run (two people, 6 frames) with a manifest saying 25 fps.
void WriteRun(const ScratchDir& dir) {
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 6, .fps = 25.0});
  RunManifest manifest;
  manifest.fps = 25.0;
  manifest.frames = 6;
  WriteRunManifest(RunManifestPath(dir.Path("run")), manifest);
}

TEST(ExportCommand, WritesEveryPersonAtTheManifestsFrameRate) {
  ScratchDir dir;
  WriteRun(dir);
  std::ostringstream out, err;
  ASSERT_EQ(RunExport(Args(dir.Path("run"), "bvh"), out, err), 0) << err.str();
  EXPECT_THAT(out.str(), HasSubstr("person_0.bvh: person 0, frames 0-5 (6), 52 joints; 6 fitted"));
  EXPECT_THAT(out.str(), HasSubstr("exported 2 bvh files at 25 fps"));
  EXPECT_THAT(ReadText(dir.Path("run/export/person_1.bvh")), HasSubstr("Frame Time: 0.04000000"));

  ExportArgs args = Args(dir.Path("run"), "trc", 50.0);
  args.out_dir = dir.Path("trc");
  args.person = 1;
  args.units = "cm";
  std::ostringstream trc;
  ASSERT_EQ(RunExport(args, trc, err), 0) << err.str();
  EXPECT_THAT(trc.str(), HasSubstr("person_1.trc: person 1, frames 0-5 (6), 25 markers"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("trc/person_0.trc")));
  EXPECT_THAT(ReadText(dir.Path("trc/person_1.trc")), HasSubstr("50\t50\t6\t25\tcm\t50\t1\t6\n"));

  for (const std::string format : {"glb", "fbx"}) {
    std::ostringstream mesh;
    ASSERT_EQ(RunExport(Args(dir.Path("run"), format), mesh, err), 0) << err.str();
    EXPECT_THAT(mesh.str(), HasSubstr("person_0." + format + ": person 0, frames 0-5 (6), 52 joints, a mesh of "));
    EXPECT_THAT(mesh.str(), HasSubstr("vertices with 0 expression morph targets; 6 fitted"));
    EXPECT_TRUE(std::filesystem::exists(dir.Path("run/export/person_1." + format)));
  }
}

TEST(ExportCommand, BadInputExitsWithTwoAndTheFix) {
  ScratchDir dir;
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 2});
  const auto run = [&](const ExportArgs& args) {
    std::ostringstream out, err;
    EXPECT_EQ(RunExport(args, out, err), 2) << out.str();
    return err.str();
  };
  EXPECT_THAT(run(Args(dir.Path("run"), "bvh")), HasSubstr("inputs.json is missing"));
  EXPECT_THAT(run(Args(dir.Path("run"), "bvh")), HasSubstr("--fps"));
  EXPECT_THAT(run(Args(dir.Path("run"), "obj", 30)), HasSubstr("expected bvh, trc, glb or fbx"));
  ExportArgs millimetres = Args(dir.Path("run"), "bvh", 30);
  millimetres.units = "mm";
  EXPECT_THAT(run(millimetres), HasSubstr("--units mm: expected m or cm"));
  ExportArgs glb_in_cm = Args(dir.Path("run"), "glb", 30);
  glb_in_cm.units = "cm";
  EXPECT_THAT(run(glb_in_cm), HasSubstr("glb files are in metres"));
  ExportArgs no_model = Args(dir.Path("run"), "glb", 30);
  no_model.smplx_model = dir.Path("SMPLX_NEUTRAL.npz");
  EXPECT_THAT(run(no_model), HasSubstr("SMPLX_NEUTRAL.npz"));
  EXPECT_THAT(run(Args(dir.Path("nowhere"), "trc", 30)), HasSubstr("no such run folder"));
  EXPECT_THAT(run(Args(dir.Path("nowhere"), "trc")), HasSubstr("no such run folder"));
}

}  // namespace
}  // namespace tcap
