// The importer's one op table: every op is registered once with its inference, the ops with
// a converter are those the ONNX pass writes, and the static pass and the converter both
// look ops up there, rejecting an op outside it (or without a converter) by the same message.

#include "tools/model_import/op_rules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "common/io/io_error.h"
#include "tools/model_import/tfjs_to_onnx.h"
#include "tests/support/error_message.h"
#include "tests/tools/model_import/tiny_tfjs_model.h"

namespace tcap::dnn::detail {
namespace {

using ::testing::HasSubstr;

constexpr const char* kUnsupported =
    ": op not supported by the importer; cut the graph before it (the recipe's outputs in models/recipes.json)";

/// A node of op `op` in model "m.json", for lookups.
TfjsNode NodeOf(const std::string& name, const std::string& op) { return TfjsNode{name, op, {}, {}, "m.json"}; }

TEST(SupportedOps, EveryOpHasAnInference) {
  ASSERT_FALSE(SupportedOps().empty());
  for (const auto& [op, rule] : SupportedOps()) EXPECT_NE(rule.infer, nullptr) << op;
}

TEST(SupportedOps, ConvertsAllButTheFoldedOnlyOps) {
  std::set<std::string> converted, folded_only;
  for (const auto& [op, rule] : SupportedOps()) (rule.convert ? converted : folded_only).insert(op);
  EXPECT_EQ(converted,
            (std::set<std::string>{"Abs", "Add", "AddN", "AddV2", "AvgPool", "BiasAdd", "Cast", "ConcatV2", "Conv2D",
                                   "Conv2DBackpropInput", "DepthToSpace", "DepthwiseConv2dNative", "Div", "Elu", "Exp",
                                   "ExpandDims", "FusedDepthwiseConv2dNative", "Identity", "LeakyRelu", "MatMul",
                                   "MaxPool", "Maximum", "Mean", "Minimum", "MirrorPad", "Mul", "Neg", "Pad", "PadV2",
                                   "Placeholder", "Prelu", "RealDiv", "Relu", "Relu6", "Reshape", "ResizeBilinear",
                                   "ResizeNearestNeighbor", "Sigmoid", "Snapshot", "Sqrt", "Squeeze", "StopGradient",
                                   "Sub", "Tanh", "Unpack", "_FusedConv2D", "_FusedMatMul"}));
  EXPECT_EQ(folded_only, (std::set<std::string>{"Const", "FloorDiv", "Pack", "Rsqrt", "Shape", "Size", "Square",
                                                "SquaredDifference", "StridedSlice"}));
}

TEST(AddOps, RegistersEachOpOnceWithAnInference) {
  OpRules rules;
  AddOps(rules, {"Relu"}, SupportedOps().at("Relu"));
  EXPECT_THAT(testing::ErrorMessage<std::logic_error>([&] { AddOps(rules, {"Relu"}, SupportedOps().at("Relu")); }),
              HasSubstr("op Relu is registered twice"));
  EXPECT_THAT(testing::ErrorMessage<std::logic_error>([&] { AddOps(rules, {"Nothing"}, OpRule{}); }),
              HasSubstr("op rule of Nothing has no inference"));
}

TEST(OpLookup, BothPassesFindAConvertedOpInTheTable) {
  const TfjsNode relu = NodeOf("relu", "Relu");
  EXPECT_EQ(InferenceOf(relu), SupportedOps().at("Relu").infer);
  EXPECT_EQ(ConverterOf(relu), SupportedOps().at("Relu").convert);
}

TEST(OpLookup, AFoldedOnlyOpIsInferredButNotConverted) {
  const TfjsNode shape = NodeOf("shape", "Shape");
  EXPECT_EQ(InferenceOf(shape), SupportedOps().at("Shape").infer);
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ConverterOf(shape); }),
              HasSubstr(std::string("m.json: node \"shape\" (Shape)") + kUnsupported));
}

TEST(OpLookup, AnUnknownOpIsRejectedByBothPassesNamingTheOp) {
  const TfjsNode nms = NodeOf("nms", "NonMaxSuppressionV5");
  const std::string want = std::string("m.json: node \"nms\" (NonMaxSuppressionV5)") + kUnsupported;
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { InferenceOf(nms); }), HasSubstr(want));
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ConverterOf(nms); }), HasSubstr(want));
}

// End to end: an inferred-only op (Rsqrt) may feed folded shape arithmetic, but its own
// value, which would need its converter, is rejected naming it.
TEST(OpLookup, ConversionUsesTheInferenceOfAnOpItCannotConvert) {
  testing_dnn::TinyModel m;
  m.Input("image", 1);
  m.Node("rsqrt", "Rsqrt", {"image"});
  m.Node("shape", "Shape", {"rsqrt"});
  m.Node("relu", "Relu", {"image"});
  m.Node("same", "Reshape", {"relu", "shape"});
  testing_dnn::ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(m.Write(dir, "rsqrt"));
  auto options = [](const std::string& tensor) {
    ConversionOptions o;
    o.input_height = o.input_width = 2;
    o.outputs = {{tensor, "out"}};
    return o;
  };
  const ConversionResult r = ConvertToOnnx(model, options("same"));
  EXPECT_EQ(r.tf_ops.at("Rsqrt"), 1);
  EXPECT_EQ(r.outputs.at(0).second, (std::vector<std::int64_t>{1, 2, 2, 1}));
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ConvertToOnnx(model, options("rsqrt")); }),
              HasSubstr("node \"rsqrt\" (Rsqrt)" + std::string(kUnsupported)));
}

}  // namespace
}  // namespace tcap::dnn::detail
