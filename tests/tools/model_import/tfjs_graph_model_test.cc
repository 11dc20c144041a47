// Reading TF.js graph models: nodes, attributes (base64 strings, int lists), decoded weights,
// and errors that name the file and the fix.

#include "tools/model_import/tfjs_graph_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/io/io_error.h"
#include "tests/support/error_message.h"
#include "tests/tools/model_import/tiny_tfjs_model.h"

namespace tcap::dnn {
namespace {

using ::testing::HasSubstr;
using testing_dnn::TinyModel;

TinyModel ConvModel() {
  TinyModel m;
  m.Input("image", 2);
  m.Const("w", {1, 1, 2, 1}, {0.5f, -1.0f}, "float16");
  m.Const("b", {1}, {3.0f}, "uint8", 0.5, -1.0);
  m.Node("conv", "_FusedConv2D", {"image", "w", "b", "^image"},
         {{"strides", testing_dnn::AttrInts({1, 2, 2, 1})},
          {"padding", testing_dnn::AttrString("SAME")},
          {"fused_ops", testing_dnn::AttrStrings({"BiasAdd", "Relu6"})},
          {"num_args", testing_dnn::AttrInt(1)}});
  return m;
}

TEST(TfjsGraphModel, ReadsNodesAttributesAndWeights) {
  testing_dnn::ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(ConvModel().Write(dir, "tiny"));
  ASSERT_EQ(model.nodes().size(), 4u);
  const TfjsNode* conv = model.FindNode("conv");
  ASSERT_NE(conv, nullptr);
  EXPECT_EQ(conv->op, "_FusedConv2D");
  ASSERT_EQ(conv->inputs.size(), 3u);  // the control input "^image" is dropped
  EXPECT_EQ(conv->inputs[1].node, "w");
  EXPECT_EQ(conv->Ints("strides"), (std::vector<std::int64_t>{1, 2, 2, 1}));
  EXPECT_EQ(conv->String("padding", ""), "SAME");
  EXPECT_EQ(conv->Strings("fused_ops"), (std::vector<std::string>{"BiasAdd", "Relu6"}));
  EXPECT_EQ(conv->Int("num_args", 0), 1);
  EXPECT_EQ(conv->Int("absent", 7), 7);
  EXPECT_EQ(model.FindNode("image")->Shape("shape"), (std::vector<std::int64_t>{1, -1, -1, 2}));
  EXPECT_EQ(model.FindWeight("w")->floats, (std::vector<float>{0.5f, -1.0f}));
  EXPECT_EQ(model.FindWeight("b")->floats, (std::vector<float>{3.0f}));
  EXPECT_EQ(model.source_files().size(), 2u);
}

TEST(TensorName, ParsesOutputIndices) {
  EXPECT_EQ(TensorName::Parse("TopKV2:1").node, "TopKV2");
  EXPECT_EQ(TensorName::Parse("TopKV2:1").index, 1);
  EXPECT_EQ(TensorName::Parse("a/b").Key(), "a/b");
  EXPECT_EQ(TensorName::Parse("a/b:0").Key(), "a/b");
  EXPECT_THROW(TensorName::Parse("^ctrl"), std::invalid_argument);
}

TEST(TfjsGraphModel, ShortShardNamesTheBinFileAndTheWeight) {
  testing_dnn::ScratchDir dir;
  const std::string path = ConvModel().Write(dir, "tiny", 1);
  const std::string msg = testing::ErrorMessage<IoError>([&] { TfjsGraphModel::Load(path); });
  EXPECT_THAT(msg, HasSubstr(dir.Path("tiny.bin") + ": holds 4 bytes, the weightsManifest needs 5 (weight \"b\""));
}

TEST(TfjsGraphModel, MissingShardAndBadJsonNameTheFile) {
  testing_dnn::ScratchDir dir;
  const std::string path = ConvModel().Write(dir, "tiny");
  std::filesystem::remove(dir.Path("tiny.bin"));
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { TfjsGraphModel::Load(path); }),
              HasSubstr(dir.Path("tiny.bin") + ": weight shard of " + path + " cannot be read (run scripts/fetch_models.sh)"));
  const std::string bad = dir.Write("bad.json", "{\"modelTopology\": [");
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { TfjsGraphModel::Load(bad); }), HasSubstr(bad + ": invalid JSON"));
  const std::string layers = dir.Write("layers.json", R"({"format": "layers-model", "modelTopology": {}})");
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { TfjsGraphModel::Load(layers); }), HasSubstr("not a TF.js graph model"));
}

}  // namespace
}  // namespace tcap::dnn
