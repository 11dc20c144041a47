#pragma once
/// @file TensorFlow's convolution and pooling padding rules, made explicit for ONNX
/// (TF nn_ops "SAME"/"VALID", tensorflow/core/framework/kernel_shape_util.cc).

#include <cstdint>

namespace tcap::dnn {

/// Padding of one spatial axis, in input pixels before and after.
struct AxisPadding {
  std::int64_t begin = 0;
  std::int64_t end = 0;
};

/// TF "SAME" padding of an axis of `input` pixels: the output has ceil(input / stride)
/// pixels and the total padding max((out - 1) * stride + (kernel - 1) * dilation + 1 - input, 0)
/// is split with the odd pixel at the end. Stride-2 convolutions on even sizes therefore
/// pad asymmetrically (0 before, 1 after for a 3x3 kernel), which ONNX's symmetric
/// auto_pad does not reproduce; explicit pads do.
/// @throws std::invalid_argument when a size is not positive.
AxisPadding SamePadding(std::int64_t input, std::int64_t kernel, std::int64_t stride, std::int64_t dilation);

/// Output size of a convolution or pooling axis with explicit padding `pad`:
/// floor((input + begin + end - (kernel - 1) * dilation - 1) / stride) + 1.
std::int64_t ConvOutputSize(std::int64_t input, std::int64_t kernel, std::int64_t stride, std::int64_t dilation,
                            AxisPadding pad);

}  // namespace tcap::dnn
