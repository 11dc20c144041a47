// A real client reads the exports: Debian's Blender imports each BVH, GLB and FBX (the
// test setup installs it: scripts/setup.sh --tests). Skipped, with a message, where
// Blender is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/body_model/builtin_model.h"
#include "fusion/export/humanoid_joints.h"
#include "fusion/export/run_export.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap::exporter {
namespace {

using testing_io::ReadText;
using testing_io::ScratchDir;

bool HaveBlender() { return std::system("command -v blender > /dev/null 2>&1") == 0; }

/// Runs import_animation.py on `file` and returns its JSON (fails the test when Blender fails).
nlohmann::json ImportInBlender(const ScratchDir& dir, const std::string& file, double scale, double fps, int frame) {
  const std::string script = std::string(TCAP_SOURCE_DIR) + "/tests/fusion/export/blender/import_animation.py";
  const std::string out = dir.Path("blender.json"), log = dir.Path("blender.log");
  const std::string command = "blender -b --factory-startup --python '" + script + "' -- '" + file + "' " +
                              std::to_string(scale) + " " + std::to_string(fps) + " " + std::to_string(frame) +
                              " '" + out + "' > '" + log + "' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << ReadText(log);
  const std::string text = ReadText(out);
  EXPECT_FALSE(text.empty()) << "Blender wrote no report; its log:\n" << ReadText(log);
  return text.empty() ? nlohmann::json::object() : nlohmann::json::parse(text);
}

/// Blender's world position of a tcap world point: the importers turn BVH's, glTF's and
/// FBX's y up into Blender's z up, which undoes the export's z-up-to-y-up turn, so the
/// axes are tcap's.
Eigen::Vector3d Head(const nlohmann::json& report, const std::string& bone) {
  const std::vector<double> v = report["heads"][bone].get<std::vector<double>>();
  return {v[0], v[1], v[2]};
}

/// Exports the synthetic run as `format`, imports every file in Blender and checks the
/// bones, the frames (Blender's first frame `first_key`), the mesh and where the wrists,
/// hips and a foot are in run frame 12.
void ExpectBlenderReads(ExportFormat format, double scale, double first_key, bool mesh) {
  ScratchDir dir;
  // Person 0 misses fits in frames 5-6 (posed from the skeleton), is absent in frame 0, and
  // its fitted shape drifts by +-0.2 betas as on the real footage (stature +-0.8 cm).
  const testing_export::SyntheticRun run = testing_export::WriteSyntheticRun(
      dir.Path("run"),
      {.frames = 20, .fps = 30.0, .frames_without_fit = {5, 6}, .frames_absent = {0}, .betas_drift = 0.2});
  RunExportOptions options;
  options.run_dir = dir.Path("run");
  options.format = format;
  options.fps = run.fps;
  const std::vector<ExportedFile> files = ExportRun(BuiltinBodyModel(), options);
  ASSERT_EQ(files.size(), 2u);
  for (const ExportedFile& file : files) {
    SCOPED_TRACE(file.path);
    const int frame = 12 - file.first_frame;  // run frame 12, a fitted frame of both people
    const nlohmann::json report = ImportInBlender(dir, file.path, scale, run.fps, frame);
    ASSERT_TRUE(report.contains("bones"));
    std::vector<std::string> expected;
    for (const HumanoidJoint& j : HumanoidJoints()) expected.push_back(j.name);
    std::vector<std::string> bones = report["bones"].get<std::vector<std::string>>();
    std::sort(bones.begin(), bones.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(bones, expected);
    EXPECT_NEAR(report["frame_range"][0].get<double>(), first_key, 1e-3);
    EXPECT_NEAR(report["frame_range"][1].get<double>(), first_key + file.frames - 1, 1e-3);
    EXPECT_NEAR(report["fps"].get<double>(), 30.0, 1e-3);  // Blender keeps fps_base as a float
    EXPECT_EQ(report["mesh_vertices"].get<int>(), mesh ? file.mesh_vertices : 0);
    const BodyModelParams& fit = run.params[file.person_id][12];
    for (const auto& [bone, joint] : {std::pair{"LeftHand", smplx::kLeftWrist}, {"RightHand", smplx::kRightWrist},
                                      {"Hips", smplx::kPelvis}, {"LeftFoot", smplx::kLeftAnkle}}) {
      const double error = (Head(report, bone) - testing_export::PosedJoint(fit, joint)).norm();
      EXPECT_LT(error, 0.01) << bone;
      const std::string key =
          std::string(ExportFormatName(format)) + "_person" + std::to_string(file.person_id) + "_" + bone + "_error_cm";
      ::testing::Test::RecordProperty(key, std::to_string(100 * error));
      std::cout << ExportFormatName(format) << " person " << file.person_id << " " << bone << ": Blender vs tcap "
                << 100 * error << " cm\n";
    }
  }
}

TEST(BlenderImport, ABvhImportsWithItsBonesFramesAndWristsWhereTcapPutsThem) {
  if (!HaveBlender()) GTEST_SKIP() << "blender is not installed (scripts/setup.sh --tests installs it)";
  ExpectBlenderReads(ExportFormat::kBvh, 0.01, 1.0, false);  // cm -> m
}

TEST(BlenderImport, AGlbImportsWithItsMeshBonesFramesAndWristsWhereTcapPutsThem) {
  if (!HaveBlender()) GTEST_SKIP() << "blender is not installed (scripts/setup.sh --tests installs it)";
  ExpectBlenderReads(ExportFormat::kGlb, 1.0, 0.0, true);
}

TEST(BlenderImport, AnFbxImportsWithItsMeshBonesFramesAndWristsWhereTcapPutsThem) {
  if (!HaveBlender()) GTEST_SKIP() << "blender is not installed (scripts/setup.sh --tests installs it)";
  ExpectBlenderReads(ExportFormat::kFbx, 1.0, 1.0, true);
}

TEST(BlenderImport, AGlbsExpressionMorphTargetsBecomeShapeKeysWithTheFitsWeightsAndTheFbxGoesWithout) {
  if (!HaveBlender()) GTEST_SKIP() << "blender is not installed (scripts/setup.sh --tests installs it)";
  // The built-in model with expressions that move the mesh (as an official SMPL-X file's
  // do): expression e pushes mesh vertex 10 e forward by 1 cm.
  BodyModelData data = MakeBuiltinBodyModelData();
  for (int e = 0; e < smplx::kExpressionCount; ++e) data.expression_dirs(3 * (10 * e) + 2, e) = 0.01;
  const BodyModel model(std::move(data));
  ScratchDir dir;
  const testing_export::SyntheticRun run = testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 16});
  RunExportOptions options;
  options.run_dir = dir.Path("run");
  options.format = ExportFormat::kGlb;
  options.fps = run.fps;
  options.person = 1;
  const std::vector<ExportedFile> files = ExportRun(model, options);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].morph_targets, smplx::kExpressionCount);
  // fps 0: the importer reads the rate from the GLB's own keys, as tools/blender does by default.
  const nlohmann::json report = ImportInBlender(dir, files[0].path, 1.0, 0.0, 12);
  EXPECT_NEAR(report["fps"].get<double>(), run.fps, 1e-3);
  ASSERT_EQ(report["shape_keys"].size(), static_cast<size_t>(smplx::kExpressionCount));
  for (int e = 0; e < smplx::kExpressionCount; ++e) {
    const std::string name = "expression_" + std::to_string(e);
    ASSERT_TRUE(report["shape_keys"].contains(name)) << name;
    EXPECT_NEAR(report["shape_keys"][name].get<double>(), run.params[1][12].expression[e], 1e-4) << name;
  }
  options.format = ExportFormat::kFbx;  // no blend shapes (fbx_writer.h), and Blender reads it
  const std::vector<ExportedFile> fbx = ExportRun(model, options);
  EXPECT_EQ(fbx.at(0).morph_targets, 0);
  const nlohmann::json fbx_report = ImportInBlender(dir, fbx.at(0).path, 1.0, run.fps, 12);
  EXPECT_EQ(fbx_report["bones"].size(), HumanoidJoints().size());
  EXPECT_TRUE(fbx_report["shape_keys"].empty());
}

}  // namespace
}  // namespace tcap::exporter
