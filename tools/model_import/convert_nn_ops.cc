// Converters of the network ops: convolutions (plain, depthwise, transposed, with TF.js's
// fused bias and activation), pooling, activations, MatMul/Gemm, Mean, Resize, DepthToSpace.

#include "tools/model_import/converter.h"
#include "tools/model_import/tf_padding.h"
#include "common/io/io_error.h"

namespace tcap::dnn::detail {
namespace {

/// ONNX pads [top, left, bottom, right] of a conv/pool node on an input of `in_shape` (NHWC).
std::vector<std::int64_t> Pads(const TfjsNode& n, const std::vector<std::int64_t>& in_shape, std::int64_t kh,
                               std::int64_t kw, std::int64_t sh, std::int64_t sw, std::int64_t dh, std::int64_t dw) {
  const std::string padding = n.String("padding", "VALID");
  if (padding == "SAME") {
    const AxisPadding y = SamePadding(in_shape[1], kh, sh, dh), x = SamePadding(in_shape[2], kw, sw, dw);
    return {y.begin, x.begin, y.end, x.end};
  }
  if (padding == "EXPLICIT") {
    const auto p = n.Ints("explicit_paddings");  // NHWC pairs, checked by the static pass
    return {p[2], p[4], p[3], p[5]};
  }
  return {0, 0, 0, 0};
}

/// The activations TF.js fuses into _FusedConv2D / FusedDepthwiseConv2dNative / _FusedMatMul.
/// Returns the output after the bias (already an input of the main node) and activation.
/// `args` are the extra inputs: args[0] = bias, args[1] = Prelu alpha.
std::string FusedActivation(Converter& c, const TfjsNode& n, const std::string& x, Layout layout, size_t first_arg) {
  const auto ops = n.Strings("fused_ops");
  if (ops.size() < 2) return x;
  if (ops.size() > 2) throw IoError(n.Where() + ": fused_ops with more than one activation");
  const Tensor* alpha = ops[1] == "Prelu" ? &c.ConstInput(n, first_arg + 1, "Prelu alpha") : nullptr;
  return c.Activation(n, ops[1], x, layout, alpha, n.name);
}

/// The bias of a fused node: inputs[first_arg] when fused_ops starts with BiasAdd.
const Tensor* FusedBias(Converter& c, const TfjsNode& n, size_t first_arg) {
  const auto ops = n.Strings("fused_ops");
  if (ops.empty()) return nullptr;
  if (ops[0] != "BiasAdd")
    throw IoError(n.Where() + ": fused op \"" + ops[0] + "\" is not supported (only BiasAdd, then an activation)");
  return &c.ConstInput(n, first_arg, "bias");
}

Value ConvLike(Converter& c, const TfjsNode& n, bool depthwise) {
  const Value& x = c.Emit(n.inputs.at(0));
  const std::string input = c.AsNchw(x, n);
  const Tensor& filter = c.ConstInput(n, 1, "filter");
  const std::int64_t kh = filter.shape[0], kw = filter.shape[1];
  std::int64_t group = 1;
  Tensor weights;
  if (depthwise) {
    // [kh, kw, C, M] -> [C*M, 1, kh, kw]; output channel c*M + m, as in TF.
    weights = Transpose(filter, {2, 3, 0, 1});
    weights.shape = {filter.shape[2] * filter.shape[3], 1, kh, kw};
    group = filter.shape[2];
  } else {
    weights = Transpose(filter, {3, 2, 0, 1});  // HWIO -> OIHW
  }
  std::vector<std::string> inputs = {input, c.Constant(weights, n.name + "/weights")};
  if (const Tensor* bias = FusedBias(c, n, 2)) inputs.push_back(c.Constant(*bias, n.name + "/bias"));
  const auto [sh, sw] = SpatialAttr(n, "strides");
  const auto [dh, dw] = SpatialAttr(n, "dilations");
  onnx::NodeProto& conv = c.builder().AddNode("Conv", inputs, n.name + (n.Strings("fused_ops").size() > 1 ? "/conv" : ""));
  SetAttr(conv, "kernel_shape", std::vector<std::int64_t>{kh, kw});
  SetAttr(conv, "strides", std::vector<std::int64_t>{sh, sw});
  SetAttr(conv, "dilations", std::vector<std::int64_t>{dh, dw});
  SetAttr(conv, "pads", Pads(n, x.shape, kh, kw, sh, sw, dh, dw));
  SetAttr(conv, "group", group);
  const std::string out = FusedActivation(c, n, OnnxGraphBuilder::Output(conv), Layout::kNchw, 2);
  return c.Make(n, out, Layout::kNchw);
}

Value ConvTranspose(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(2));
  const Tensor& filter = c.ConstInput(n, 1, "filter");  // [kh, kw, out_channels, in_channels]
  const std::vector<std::int64_t>& out_shape = c.Info(n).shape;
  const std::int64_t kh = filter.shape[0], kw = filter.shape[1];
  const auto [sh, sw] = SpatialAttr(n, "strides");
  const auto [dh, dw] = SpatialAttr(n, "dilations");
  // TF pads the forward convolution (out -> in); ConvTranspose crops the same pixels.
  std::vector<std::int64_t> pads = {0, 0, 0, 0}, extra(2);
  if (n.String("padding", "VALID") == "SAME") {
    const AxisPadding y = SamePadding(out_shape[1], kh, sh, dh), xp = SamePadding(out_shape[2], kw, sw, dw);
    pads = {y.begin, xp.begin, y.end, xp.end};
  }
  for (int a = 0; a < 2; ++a) {
    const std::int64_t in = x.shape[1 + a], s = a ? sw : sh, k = a ? kw : kh, d = a ? dw : dh;
    extra[a] = out_shape[1 + a] - (s * (in - 1) + (k - 1) * d + 1 - pads[a] - pads[a + 2]);
    if (extra[a] < 0 || extra[a] >= s) throw IoError(n.Where() + ": output_shape does not fit the input and strides");
  }
  onnx::NodeProto& node = c.builder().AddNode(
      "ConvTranspose", {c.AsNchw(x, n), c.Constant(Transpose(filter, {3, 2, 0, 1}), n.name + "/weights")}, n.name);
  SetAttr(node, "kernel_shape", std::vector<std::int64_t>{kh, kw});
  SetAttr(node, "strides", std::vector<std::int64_t>{sh, sw});
  SetAttr(node, "dilations", std::vector<std::int64_t>{dh, dw});
  SetAttr(node, "pads", pads);
  if (extra[0] || extra[1]) SetAttr(node, "output_padding", extra);
  return c.Make(n, OnnxGraphBuilder::Output(node), Layout::kNchw);
}

Value Pool(Converter& c, const TfjsNode& n, bool max) {
  const Value& x = c.Emit(n.inputs.at(0));
  const auto k = n.Ints("ksize");
  const auto [sh, sw] = SpatialAttr(n, "strides");
  onnx::NodeProto& node = c.builder().AddNode(max ? "MaxPool" : "AveragePool", {c.AsNchw(x, n)}, n.name);
  SetAttr(node, "kernel_shape", std::vector<std::int64_t>{k[1], k[2]});
  SetAttr(node, "strides", std::vector<std::int64_t>{sh, sw});
  SetAttr(node, "pads", Pads(n, x.shape, k[1], k[2], sh, sw, 1, 1));
  if (!max) SetAttr(node, "count_include_pad", std::int64_t{0});  // TF averages over real pixels only
  return c.Make(n, OnnxGraphBuilder::Output(node), Layout::kNchw);
}

Value Unary(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  const Tensor* alpha = n.op == "Prelu" ? &c.ConstInput(n, 1, "alpha") : nullptr;
  return c.Make(n, c.Activation(n, n.op, x.name, x.layout, alpha, n.name), x.layout);
}

Value MatMul(Converter& c, const TfjsNode& n) {
  if (n.Bool("transpose_a", false)) throw IoError(n.Where() + ": transpose_a is not supported");
  const std::string a = c.AsTf(c.Emit(n.inputs.at(0)));
  const bool fused = n.op == "_FusedMatMul";
  const Tensor* bias = fused ? FusedBias(c, n, 2) : nullptr;
  const std::string base = n.name + (fused && n.Strings("fused_ops").size() > 1 ? "/gemm" : "");
  std::string out;
  if (c.IsConstInput(n, 1)) {
    // OpenCV 4.6 accepts Gemm with a bias only as transB = 1: store W^T.
    const Tensor& w = c.ConstInput(n, 1, "weights");
    const Tensor wt = n.Bool("transpose_b", false) ? w : Transpose(w, {1, 0});
    std::vector<std::string> inputs = {a, c.Constant(wt, n.name + "/weights")};
    if (bias) inputs.push_back(c.Constant(*bias, n.name + "/bias"));
    onnx::NodeProto& gemm = c.builder().AddNode("Gemm", inputs, base);
    SetAttr(gemm, "transB", std::int64_t{1});
    out = OnnxGraphBuilder::Output(gemm);
  } else {
    if (n.Bool("transpose_b", false)) throw IoError(n.Where() + ": transpose_b of a computed operand is not supported");
    out = OnnxGraphBuilder::Output(c.builder().AddNode("MatMul", {a, c.AsTf(c.Emit(n.inputs[1]))}, base));
    if (bias) out = OnnxGraphBuilder::Output(c.builder().AddNode("Add", {out, c.Constant(*bias, n.name + "/bias")}, base + "/bias"));
  }
  if (fused) out = FusedActivation(c, n, out, Layout::kTf, 2);
  return c.Make(n, out, Layout::kTf);
}

Value Mean(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  std::vector<std::int64_t> axes = c.ConstInput(n, 1, "reduction_indices").AsInts();
  for (auto& a : axes) a = a < 0 ? a + static_cast<std::int64_t>(x.shape.size()) : a;
  std::sort(axes.begin(), axes.end());
  const bool keep = n.Bool("keep_dims", false);
  if (x.shape.size() == 4 && axes == std::vector<std::int64_t>{1, 2}) {
    const std::string pooled = OnnxGraphBuilder::Output(
        c.builder().AddNode("GlobalAveragePool", {c.AsNchw(x, n)}, n.name + (keep ? "" : "/pool")));
    if (keep) return c.Make(n, pooled, Layout::kNchw);
    onnx::NodeProto& flat = c.builder().AddNode("Flatten", {pooled}, n.name);
    SetAttr(flat, "axis", std::int64_t{1});
    return c.Make(n, OnnxGraphBuilder::Output(flat), Layout::kTf);  // [N, C] is the same in both orders
  }
  onnx::NodeProto& reduce = c.builder().AddNode("ReduceMean", {c.AsTf(x)}, n.name);
  SetAttr(reduce, "axes", axes);
  SetAttr(reduce, "keepdims", std::int64_t{keep ? 1 : 0});
  return c.Make(n, OnnxGraphBuilder::Output(reduce), Layout::kTf);
}

Value Resize(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  const std::vector<std::int64_t>& out = c.Info(n).shape;
  const bool bilinear = n.op == "ResizeBilinear";
  const bool align = n.Bool("align_corners", false), half = n.Bool("half_pixel_centers", false);
  const std::string roi = c.builder().AddEmptyInitializer(n.name + "/roi");
  const std::string scales = c.builder().AddEmptyInitializer(n.name + "/scales");
  const std::string sizes = c.Constant(Tensor::Ints({4}, {out[0], out[3], out[1], out[2]}), n.name + "/sizes");
  onnx::NodeProto& node = c.builder().AddNode("Resize", {c.AsNchw(x, n), roi, scales, sizes}, n.name);
  SetAttr(node, "mode", std::string(bilinear ? "linear" : "nearest"));
  std::string transform = "asymmetric";
  if (align) transform = "align_corners";
  else if (half) transform = bilinear ? "half_pixel" : "tf_half_pixel_for_nn";
  SetAttr(node, "coordinate_transformation_mode", transform);
  if (!bilinear) SetAttr(node, "nearest_mode", std::string(align ? "round_prefer_ceil" : "floor"));
  return c.Make(n, OnnxGraphBuilder::Output(node), Layout::kNchw);
}

Value DepthToSpace(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  onnx::NodeProto& node = c.builder().AddNode("DepthToSpace", {c.AsNchw(x, n)}, n.name);
  SetAttr(node, "blocksize", n.Int("block_size", 0));
  SetAttr(node, "mode", std::string("DCR"));  // TF's channel order: (row, column, channel)
  return c.Make(n, OnnxGraphBuilder::Output(node), Layout::kNchw);
}

}  // namespace

void RegisterNnOps(std::map<std::string, OpConverter>& ops) {
  ops["Conv2D"] = ops["_FusedConv2D"] = [](Converter& c, const TfjsNode& n) { return ConvLike(c, n, false); };
  ops["DepthwiseConv2dNative"] = ops["FusedDepthwiseConv2dNative"] = [](Converter& c, const TfjsNode& n) {
    return ConvLike(c, n, true);
  };
  ops["Conv2DBackpropInput"] = ConvTranspose;
  ops["MaxPool"] = [](Converter& c, const TfjsNode& n) { return Pool(c, n, true); };
  ops["AvgPool"] = [](Converter& c, const TfjsNode& n) { return Pool(c, n, false); };
  for (const char* op : {"Relu", "Relu6", "Sigmoid", "Tanh", "Elu", "LeakyRelu", "Prelu", "Abs", "Exp", "Neg", "Sqrt"})
    ops[op] = Unary;
  ops["MatMul"] = ops["_FusedMatMul"] = MatMul;
  ops["Mean"] = Mean;
  ops["ResizeBilinear"] = ops["ResizeNearestNeighbor"] = Resize;
  ops["DepthToSpace"] = DepthToSpace;
}

}  // namespace tcap::dnn::detail
