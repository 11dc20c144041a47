// Static shapes and folding at a fixed input size: MoveNet's Shape -> StridedSlice -> Mul
// resize arithmetic becomes a constant.

#include "tools/model_import/static_info.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/io/io_error.h"
#include "tests/support/error_message.h"
#include "tests/tools/model_import/tiny_tfjs_model.h"

namespace tcap::dnn {
namespace {

using testing_dnn::AttrInt;

TEST(InferStaticInfo, FoldsShapeArithmeticOfDynamicResizes) {
  testing_dnn::TinyModel m;
  m.Input("image", 3);
  m.Node("shape", "Shape", {"image"});
  m.IntConst("begin", {1}, {1});
  m.IntConst("end", {1}, {3});
  m.IntConst("stride", {1}, {1});
  m.Node("hw", "StridedSlice", {"shape", "begin", "end", "stride"},
         {{"begin_mask", AttrInt(0)}, {"end_mask", AttrInt(0)}, {"shrink_axis_mask", AttrInt(0)}});
  m.IntConst("two", {2}, {2, 2});
  m.Node("size", "Mul", {"hw", "two"});
  m.IntConst("last", {1}, {-1});
  m.IntConst("end_all", {1}, {0});
  m.Node("channels", "StridedSlice", {"shape", "last", "end_all", "stride"},
         {{"end_mask", AttrInt(1)}, {"shrink_axis_mask", AttrInt(1)}});
  testing_dnn::ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(m.Write(dir, "fold"));
  const std::vector<std::int64_t> input = {1, 48, 80, 3};
  auto info = [&](const std::string& name, const std::vector<const StaticInfo*>& in) {
    return InferStaticInfo(model, *model.FindNode(name), in, input).at(0);
  };
  const StaticInfo image = info("image", {});
  EXPECT_EQ(image.shape, input);
  EXPECT_FALSE(image.value);
  const StaticInfo shape = info("shape", {&image});
  const StaticInfo begin = info("begin", {}), end = info("end", {}), stride = info("stride", {});
  const StaticInfo hw = info("hw", {&shape, &begin, &end, &stride});
  const StaticInfo two = info("two", {});
  const StaticInfo size = info("size", {&hw, &two});
  ASSERT_TRUE(size.value);
  EXPECT_EQ(size.value->ints, (std::vector<std::int64_t>{96, 160}));
  const StaticInfo last = info("last", {}), end_all = info("end_all", {});
  const StaticInfo channels = info("channels", {&shape, &last, &end_all, &stride});
  EXPECT_TRUE(channels.shape.empty());  // shrunk to a scalar
  EXPECT_EQ(channels.value->ints, (std::vector<std::int64_t>{3}));
}

TEST(InferStaticInfo, UnsupportedOpNamesTheNodeAndTheFix) {
  testing_dnn::TinyModel m;
  m.Input("image", 3);
  m.Node("nms", "NonMaxSuppressionV5", {"image"});
  testing_dnn::ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(m.Write(dir, "nms"));
  const StaticInfo image = InferStaticInfo(model, *model.FindNode("image"), {}, {1, 4, 4, 3}).at(0);
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { InferStaticInfo(model, *model.FindNode("nms"), {&image}, {}); }),
              ::testing::HasSubstr("node \"nms\" (NonMaxSuppressionV5): op not supported by the importer; cut the graph "
                                   "before it (the recipe's outputs in models/recipes.json)"));
}

TEST(BroadcastShapes, FollowsNumpyRules) {
  EXPECT_EQ(BroadcastShapes({1, 4, 4, 3}, {3}), (std::vector<std::int64_t>{1, 4, 4, 3}));
  EXPECT_EQ(BroadcastShapes({}, {2, 1}), (std::vector<std::int64_t>{2, 1}));
  EXPECT_EQ(BroadcastShapes({2, 1}, {1, 5}), (std::vector<std::int64_t>{2, 5}));
  EXPECT_THROW(BroadcastShapes({2, 3}, {4}), std::invalid_argument);
}

}  // namespace
}  // namespace tcap::dnn

namespace tcap::dnn {
namespace {

// A transposed convolution's output_shape is a constant of the exported input size; at
// another recipe input it is recomputed from the input (SAME: in * stride).
TEST(InferStaticInfo, TransposedConvolutionOutputFollowsTheImportedInputSize) {
  testing_dnn::TinyModel m;
  m.Input("x", 3);
  m.IntConst("output_shape", {4}, {1, 8, 8, 2});
  m.Const("filter", {2, 2, 2, 3}, std::vector<float>(24, 0.5f));
  m.Node("up", "Conv2DBackpropInput", {"output_shape", "filter", "x"},
         {{"strides", testing_dnn::AttrInts({1, 2, 2, 1})}, {"padding", testing_dnn::AttrString("SAME")}});
  testing_dnn::ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(m.Write(dir, "up"));
  auto output_at = [&](std::int64_t side) {
    const std::vector<std::int64_t> input = {1, side, side, 3};
    auto info = [&](const std::string& name, const std::vector<const StaticInfo*>& in) {
      return InferStaticInfo(model, *model.FindNode(name), in, input).at(0);
    };
    const StaticInfo x = info("x", {}), shape = info("output_shape", {}), filter = info("filter", {});
    return info("up", {&shape, &filter, &x}).shape;
  };
  EXPECT_EQ(output_at(4), (std::vector<std::int64_t>{1, 8, 8, 2}));  // the exported size: the constant
  EXPECT_EQ(output_at(2), (std::vector<std::int64_t>{1, 4, 4, 2}));
  EXPECT_EQ(output_at(6), (std::vector<std::int64_t>{1, 12, 12, 2}));
}

}  // namespace
}  // namespace tcap::dnn
