// TF "SAME" padding made explicit: the odd pixel goes at the end, so stride-2 kernels on
// even sizes pad asymmetrically.

#include "tools/model_import/tf_padding.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcap::dnn {
namespace {

void ExpectPad(AxisPadding p, std::int64_t begin, std::int64_t end) {
  EXPECT_EQ(p.begin, begin);
  EXPECT_EQ(p.end, end);
}

TEST(SamePadding, MatchesTensorFlow) {
  ExpectPad(SamePadding(224, 3, 2, 1), 0, 1);  // out 112: (111 * 2 + 3) - 224 = 1
  ExpectPad(SamePadding(225, 3, 2, 1), 1, 1);  // out 113: 2
  ExpectPad(SamePadding(256, 5, 1, 1), 2, 2);
  ExpectPad(SamePadding(7, 2, 2, 1), 0, 1);    // out 4: (3 * 2 + 2) - 7 = 1
  ExpectPad(SamePadding(8, 2, 2, 1), 0, 0);    // 2x2 max pool on an even size
  ExpectPad(SamePadding(10, 3, 1, 2), 2, 2);   // dilated kernel spans 5
  ExpectPad(SamePadding(1, 3, 2, 1), 1, 1);
}

TEST(SamePadding, OutputSizeIsCeilOfInputOverStride) {
  for (std::int64_t in : {1, 2, 7, 64, 97, 224})
    for (std::int64_t s : {1, 2, 3})
      for (std::int64_t k : {1, 2, 3, 5})
        EXPECT_EQ(ConvOutputSize(in, k, s, 1, SamePadding(in, k, s, 1)), (in + s - 1) / s) << in << " " << k << " " << s;
  EXPECT_EQ(ConvOutputSize(224, 3, 2, 1, {}), 111);  // VALID
}

TEST(SamePadding, RejectsNonPositiveSizes) {
  EXPECT_THROW(SamePadding(0, 3, 1, 1), std::invalid_argument);
  EXPECT_THROW(SamePadding(5, 3, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tcap::dnn
