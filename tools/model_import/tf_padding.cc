#include "tools/model_import/tf_padding.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tcap::dnn {

AxisPadding SamePadding(std::int64_t input, std::int64_t kernel, std::int64_t stride, std::int64_t dilation) {
  if (input <= 0 || kernel <= 0 || stride <= 0 || dilation <= 0)
    throw std::invalid_argument("SamePadding: sizes must be positive (input " + std::to_string(input) + ", kernel " +
                                std::to_string(kernel) + ", stride " + std::to_string(stride) + ", dilation " +
                                std::to_string(dilation) + ")");
  const std::int64_t output = (input + stride - 1) / stride;
  const std::int64_t effective_kernel = (kernel - 1) * dilation + 1;
  const std::int64_t total = std::max<std::int64_t>((output - 1) * stride + effective_kernel - input, 0);
  return {total / 2, total - total / 2};
}

std::int64_t ConvOutputSize(std::int64_t input, std::int64_t kernel, std::int64_t stride, std::int64_t dilation,
                            AxisPadding pad) {
  return (input + pad.begin + pad.end - (kernel - 1) * dilation - 1) / stride + 1;
}

}  // namespace tcap::dnn
