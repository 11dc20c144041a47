#pragma once
/// @file TF.js graph model -> ONNX (opset 11) at a fixed input size, cut at named tensors,
/// for OpenCV 4.6's ONNX importer (cv::dnn::readNetFromONNX).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tools/model_import/tfjs_graph_model.h"

namespace tcap::dnn {

/// One tensor of the cut: a TF tensor that becomes a graph output.
struct CutTensor {
  std::string tensor;  ///< TF tensor, "node" or "node:index"
  std::string name;    ///< the ONNX output name given to it (e.g. "heatmap")
};

/// What to convert and for which runtime.
struct ConversionOptions {
  /// Static input size in pixels (TF's Placeholder has -1 there, or the trained size).
  std::int64_t input_height = 0;
  std::int64_t input_width = 0;
  /// The cut: only the subgraph these tensors need is converted, which leaves in-graph
  /// post-processing (TopK, GatherNd, NMS, loops) behind. Must not be empty.
  std::vector<CutTensor> outputs;
  /// ONNX name of the (single) image input.
  std::string input_name = "input";
  /// OpenCV 4.6 rejects Clip with min/max *inputs* (the opset-11 form): true writes ReLU6 as
  /// Clip with min/max attributes (the opset-10 form, which OpenCV maps to ReLU6 and fuses
  /// into the convolution). The file is then not strictly valid opset 11: onnxruntime
  /// rejects it. false writes the standard form.
  bool clip_as_attributes = true;

  /// @throws std::invalid_argument naming the field: sizes not positive, no outputs, an
  /// output without tensor or name, duplicate output names, empty input_name.
  void Validate() const;
};

/// What ConvertToOnnx produced.
struct ConversionResult {
  std::string onnx_bytes;  ///< a serialized onnx.ModelProto
  std::string input_name;  ///< ConversionOptions::input_name
  /// The ONNX input: NCHW float32 {1, C, H, W}. An int32 image input (MoveNet) becomes float
  /// holding the same integer values (its Cast is dropped).
  std::vector<std::int64_t> input_shape;
  /// The outputs in the order of the options, with their TF (NHWC) shapes: 4-D outputs are
  /// transposed back to NHWC so that they compare element for element with TF.js.
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> outputs;
  int tf_nodes = 0;    ///< TF nodes in the cut subgraph (constants included)
  int onnx_nodes = 0;  ///< nodes written
  std::map<std::string, int> tf_ops;  ///< op histogram of the cut subgraph
};

/// Converts the subgraph of `model` that `options.outputs` need.
///
/// Layout: TF is NHWC, ONNX convolutions are NCHW. Every 4-D activation is kept NCHW and a
/// Transpose is inserted only where TF element order matters (Reshape/Squeeze of 4-D
/// tensors, MatMul inputs, graph outputs). Weights are permuted (HWIO -> OIHW; depthwise
/// HW(C*M) -> (C*M)1HW with group = C) and per-channel constants reshaped to [1,C,1,1].
/// Fused TF.js ops are split (conv + bias + Relu/Relu6/Prelu/LeakyRelu, MatMul + bias ->
/// Gemm with transB = 1, which OpenCV 4.6 needs), SAME padding becomes explicit (possibly
/// asymmetric) pads, shape arithmetic is folded, and reshape chains that come back to their
/// start are removed.
/// @throws IoError naming the model file and the node for an op outside the supported set,
/// a missing cut tensor, or a graph the fixed size makes inconsistent.
/// @throws std::invalid_argument from options.Validate().
ConversionResult ConvertToOnnx(const TfjsGraphModel& model, const ConversionOptions& options);

}  // namespace tcap::dnn
