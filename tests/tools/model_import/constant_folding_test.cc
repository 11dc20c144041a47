// Constant folding of TF ops: broadcasting, TF's integer division rules, concatenation and
// strided slices with negative steps.

#include "tools/model_import/constant_folding.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcap::dnn {
namespace {

TEST(FoldBinary, BroadcastsAndFollowsTfDivisionRules) {
  const Tensor col = Tensor::Ints({2, 1}, {10, 20}), row = Tensor::Ints({3}, {1, 2, 3});
  const Tensor diff = FoldBinary("Sub", col, row, {2, 3});
  EXPECT_EQ(diff.ints, (std::vector<std::int64_t>{9, 8, 7, 19, 18, 17}));
  const Tensor a = Tensor::Ints({2}, {-7, 7}), two = Tensor::Ints({}, {2});
  EXPECT_EQ(FoldBinary("FloorDiv", a, two, {2}).ints, (std::vector<std::int64_t>{-4, 3}));
  EXPECT_EQ(FoldBinary("Div", a, two, {2}).ints, (std::vector<std::int64_t>{-3, 3}));  // truncates
  const Tensor f = FoldBinary("RealDiv", Tensor::Floats({}, {1.0f}), Tensor::Floats({}, {3.0f}), {});
  EXPECT_EQ(f.floats[0], 1.0f / 3.0f);  // float32, rounded once
  EXPECT_THROW(FoldBinary("Pow", a, two, {2}), std::invalid_argument);
}

TEST(ConcatTensors, JoinsAlongAnInnerAxis) {
  const Tensor a = Tensor::Ints({2, 1}, {1, 2}), b = Tensor::Ints({2, 2}, {3, 4, 5, 6});
  EXPECT_EQ(ConcatTensors({&a, &b}, 1, {2, 3}).ints, (std::vector<std::int64_t>{1, 3, 4, 2, 5, 6}));
}

TEST(SliceTensor, TakesStridedAndReversedElements) {
  const Tensor x = Tensor::Ints({2, 4}, {0, 1, 2, 3, 4, 5, 6, 7});
  // Row 1, columns 3, 1 (step -2): shrunk to a vector.
  EXPECT_EQ(SliceTensor(x, {1, 3}, {1, -2}, {1, 2}, {2}).ints, (std::vector<std::int64_t>{7, 5}));
  EXPECT_EQ(CastTensor(Tensor::Floats({2}, {-1.7f, 2.9f}), DataType::kInt32).ints, (std::vector<std::int64_t>{-1, 2}));
}

}  // namespace
}  // namespace tcap::dnn
