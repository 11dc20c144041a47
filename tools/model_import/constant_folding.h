#pragma once
/// @file Evaluation of TF ops on constant tensors, for the static pass (static_info.h):
/// the shape arithmetic of dynamic graphs folds into plain constants.

#include <cstdint>
#include <string>
#include <vector>

#include "tools/model_import/tensor.h"

namespace tcap::dnn {

/// TF Cast: values converted to `to` (float -> int truncates toward zero, like TF).
Tensor CastTensor(const Tensor& t, DataType to);

/// TF elementwise `op` (Add, AddV2, Sub, Mul, RealDiv, Div, FloorDiv, Maximum, Minimum)
/// with numpy broadcasting to `out_shape`. Float operands are computed in float32 as TF
/// does (exactly rounded); integers in int64.
/// @throws std::invalid_argument for another op.
Tensor FoldBinary(const std::string& op, const Tensor& a, const Tensor& b, const std::vector<std::int64_t>& out_shape);

/// Concatenation of `parts` (same rank and dtype) along `axis` into `out_shape`.
Tensor ConcatTensors(const std::vector<const Tensor*>& parts, std::int64_t axis,
                     const std::vector<std::int64_t>& out_shape);

/// The strided slice of `x` whose element k along axis a is x[starts[a] + k * steps[a]],
/// counts[a] elements per axis (in x's rank), reshaped to `out_shape` (shrunk axes dropped).
Tensor SliceTensor(const Tensor& x, const std::vector<std::int64_t>& starts, const std::vector<std::int64_t>& steps,
                   const std::vector<std::int64_t>& counts, const std::vector<std::int64_t>& out_shape);

}  // namespace tcap::dnn
