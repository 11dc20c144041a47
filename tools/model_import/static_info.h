#pragma once
/// @file Static shapes and constant folding of a TF graph at a fixed input shape, in TF's
/// own (NHWC) semantics. The importer fixes the input size at conversion time, so every
/// shape is known and the shape arithmetic of dynamic graphs (Shape -> StridedSlice -> Mul
/// -> ResizeBilinear in MoveNet) folds into constants that ONNX receives as plain values.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tools/model_import/tensor.h"
#include "tools/model_import/tfjs_graph_model.h"

namespace tcap::dnn {

/// What is known of a TF tensor before anything runs: its dtype and shape and, when it
/// depends on constants only, its value.
struct StaticInfo {
  DataType dtype = DataType::kFloat32;
  std::vector<std::int64_t> shape;
  std::optional<Tensor> value;
};

/// Strides or dilations [1, h, w, 1] of an NHWC node as (h, w); (1, 1) when absent.
/// @throws IoError naming the node for another shape.
std::pair<std::int64_t, std::int64_t> SpatialAttr(const TfjsNode& node, const std::string& key);

/// numpy/TF broadcasting of two shapes. @throws std::invalid_argument when incompatible.
std::vector<std::int64_t> BroadcastShapes(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b);

/// The static infos of every output of `node` from those of its inputs. `placeholder_shape`
/// is the shape a Placeholder gets (the recipe's input size). Values are folded for the ops
/// whose inputs are all constant and that carry shape arithmetic: Const, Identity, Cast,
/// Shape, Size, StridedSlice, Pack, Unpack, Reshape, Squeeze, ExpandDims, ConcatV2 and the
/// binary arithmetic ops.
/// @throws IoError naming the node for an unsupported op, a missing weight, a non-constant
/// operand that must be constant (a Reshape target, a Pad amount...) or inconsistent shapes.
std::vector<StaticInfo> InferStaticInfo(const TfjsGraphModel& model, const TfjsNode& node,
                                        const std::vector<const StaticInfo*>& inputs,
                                        const std::vector<std::int64_t>& placeholder_shape);

}  // namespace tcap::dnn
