// `import` of one model from an npm-like folder: files written, the sidecar, idempotency
// (skip when up to date; redo when the sources are newer or the recipe changed), and the
// errors for a missing or wrong package and a corrupt .bin.

#include "tools/model_import/model_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/dnn.hpp>

#include <filesystem>

#include "tools/model_import/sha256.h"
#include "common/io/io_error.h"
#include "tests/support/error_message.h"
#include "tests/tools/model_import/tiny_tfjs_model.h"

namespace tcap::dnn {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// A scratch node_modules with package "@test/models" 1.0.0 holding models/relu6.json.
struct NpmFixture {
  testing_dnn::ScratchDir dir;
  std::string npm = dir.Path("node_modules");
  std::string out = dir.Path("models");
  ModelRecipe recipe;

  explicit NpmFixture(size_t bin_bytes_dropped = 0) {
    dir.Write("node_modules/@test/models/package.json", R"({"name": "@test/models", "version": "1.0.0"})");
    testing_dnn::TinyModel m;
    m.Input("image", 1);
    m.Const("w", {1, 1, 1, 2}, {2.0f, -1.0f});
    m.Node("conv", "Conv2D", {"image", "w"},
           {{"strides", testing_dnn::AttrInts({1, 1, 1, 1})}, {"padding", testing_dnn::AttrString("VALID")}});
    m.Node("relu6", "Relu6", {"conv"});
    testing_dnn::ScratchDir unused;
    const std::string json = m.Write(unused, "relu6", bin_bytes_dropped);
    dir.Write("node_modules/@test/models/models/relu6.json", testing_io::ReadText(json));
    dir.Write("node_modules/@test/models/models/relu6.bin", testing_io::ReadText(unused.Path("relu6.bin")));
    recipe.name = "relu6";
    recipe.package = "@test/models";
    recipe.version = "1.0.0";
    recipe.model_json = "models/relu6.json";
    recipe.input_height = 3;
    recipe.input_width = 4;
    recipe.range = InputRange::Parse("0..1");
    recipe.outputs = {{"relu6", "out"}};
    recipe.source = {{"name", "relu6"}, {"version", 1}};
  }
};

TEST(ImportModel, WritesOnnxAndSidecar) {
  NpmFixture f;
  const ImportReport r = ImportModel(f.recipe, f.npm, f.out);
  EXPECT_FALSE(r.skipped);
  EXPECT_EQ(r.tf_nodes, 4);  // image, w, conv, relu6
  const nlohmann::json side = nlohmann::json::parse(testing_io::ReadText(f.out + "/relu6.json"));
  EXPECT_EQ(side["input"]["shape"], (std::vector<int>{1, 1, 3, 4}));
  EXPECT_EQ(side["input"]["range"], "0..1");
  EXPECT_EQ(side["outputs"][0]["name"], "out");
  EXPECT_EQ(side["outputs"][0]["shape"], (std::vector<int>{1, 3, 4, 2}));
  EXPECT_EQ(side["outputs"][0]["layout"], "NHWC");
  EXPECT_EQ(side["source"]["package"], "@test/models");
  ASSERT_EQ(side["source"]["files"].size(), 2u);
  EXPECT_EQ(side["source"]["files"][1]["path"], "@test/models/models/relu6.bin");
  EXPECT_EQ(side["source"]["files"][1]["sha256"], Sha256File(f.npm + "/@test/models/models/relu6.bin"));
  // The file on disk is what OpenCV reads.
  cv::dnn::Net net = cv::dnn::readNetFromONNX(r.onnx_path);
  const int dims[] = {1, 1, 3, 4};
  cv::Mat x(4, dims, CV_32F, cv::Scalar(4.0f));
  net.setInput(x, "input");
  const cv::Mat y = net.forward("out");
  ASSERT_EQ(y.total(), 24u);
  EXPECT_FLOAT_EQ(y.ptr<float>()[0], 6.0f);  // min(2 * 4, 6)
  EXPECT_FLOAT_EQ(y.ptr<float>()[1], 0.0f);  // max(-4, 0)
}

TEST(ImportModel, SkipsWhenUpToDateAndRedoesWhenSourcesOrRecipeChange) {
  NpmFixture f;
  ImportModel(f.recipe, f.npm, f.out);
  EXPECT_TRUE(ImportModel(f.recipe, f.npm, f.out).skipped);
  EXPECT_FALSE(ImportModel(f.recipe, f.npm, f.out, /*force=*/true).skipped);
  // A .bin newer than the .onnx (fetched again after the import) is converted again.
  const fs::path bin = f.npm + "/@test/models/models/relu6.bin";
  fs::last_write_time(f.out + "/relu6.onnx", fs::last_write_time(bin) - std::chrono::seconds(5));
  EXPECT_FALSE(ImportModel(f.recipe, f.npm, f.out).skipped);
  EXPECT_TRUE(ImportModel(f.recipe, f.npm, f.out).skipped);
  // So is an edited recipe.
  f.recipe.source["version"] = 2;
  EXPECT_FALSE(ImportModel(f.recipe, f.npm, f.out).skipped);
  EXPECT_TRUE(ImportModel(f.recipe, f.npm, f.out).skipped);
}

TEST(ImportModel, MissingOrWrongPackageSaysToFetch) {
  NpmFixture f;
  ModelRecipe other = f.recipe;
  other.package = "@test/absent";
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ImportModel(other, f.npm, f.out); }),
              HasSubstr("@test/absent: npm package @test/absent@1.0.0 (model \"relu6\") is not there; run "
                        "scripts/fetch_models.sh"));
  other = f.recipe;
  other.version = "2.0.0";
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ImportModel(other, f.npm, f.out); }),
              HasSubstr("package.json: version 1.0.0, the recipe of \"relu6\" pins 2.0.0; run scripts/fetch_models.sh"));
}

TEST(ImportModel, CorruptBinNamesTheFileAndWritesNothing) {
  NpmFixture f(/*bin_bytes_dropped=*/3);
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ImportModel(f.recipe, f.npm, f.out); }),
              HasSubstr("models/relu6.bin: holds 5 bytes, the weightsManifest needs 8"));
  EXPECT_FALSE(fs::exists(f.out + "/relu6.onnx"));
}

}  // namespace
}  // namespace tcap::dnn
