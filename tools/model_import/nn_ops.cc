// The network ops: convolutions (plain, depthwise, transposed, with TF.js's fused bias and
// activation), pooling, activations, MatMul/Gemm, Mean, Resize, DepthToSpace. Each op's
// static inference (TF semantics, NHWC) and its ONNX converter, registered side by side.

#include <algorithm>
#include <set>

#include "tools/model_import/converter.h"
#include "tools/model_import/op_rules.h"
#include "tools/model_import/tf_padding.h"
#include "common/io/io_error.h"

namespace tcap::dnn::detail {
namespace {

using Shape = std::vector<std::int64_t>;

// Inference: output shapes at the fixed input size.

/// Output size of a TF conv/pool spatial axis for the node's padding attribute.
std::int64_t SpatialOutput(const TfjsNode& n, std::int64_t input, std::int64_t kernel, std::int64_t stride,
                           std::int64_t dilation, int axis) {
  const std::string padding = n.String("padding", "VALID");
  AxisPadding pad;
  if (padding == "SAME") pad = SamePadding(input, kernel, stride, dilation);
  else if (padding == "EXPLICIT") {
    const auto p = n.Ints("explicit_paddings");
    if (p.size() != 8) Fail(n, "explicit_paddings must have 8 values");
    pad = {p[2 * axis], p[2 * axis + 1]};
  } else if (padding != "VALID") Fail(n, "unsupported padding \"" + padding + "\"");
  return ConvOutputSize(input, kernel, stride, dilation, pad);
}

/// @throws IoError naming the node unless its data_format is NHWC.
void RequireNhwc(const TfjsNode& n) {
  const std::string format = n.String("data_format", "NHWC");
  if (format != "NHWC") Fail(n, "data_format " + format + " is not supported (TF.js graphs are NHWC)");
}

/// Elementwise activations keep their input's shape.
std::vector<StaticInfo> InferUnary(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  return {Like(In(n, in, 0))};
}

/// Convolutions and pooling over NHWC images.
std::vector<StaticInfo> InferWindowed(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  const std::string& op = n.op;
  StaticInfo out;
  RequireNhwc(n);
  const StaticInfo& x = In(n, in, 0);
  if (x.shape.size() != 4) Fail(n, "input must be 4-D NHWC, is " + ShapeString(x.shape));
  std::int64_t kh, kw, channels;
  if (op == "MaxPool" || op == "AvgPool") {
    const auto k = n.Ints("ksize");
    if (k.size() != 4 || k[0] != 1 || k[3] != 1) Fail(n, "ksize must be [1,h,w,1]");
    kh = k[1], kw = k[2], channels = x.shape[3];
  } else {
    const Shape& f = In(n, in, 1).shape;
    if (f.size() != 4) Fail(n, "filter must be 4-D, is " + ShapeString(f));
    if (f[2] != x.shape[3]) Fail(n, "filter " + ShapeString(f) + " does not match input " + ShapeString(x.shape));
    kh = f[0], kw = f[1];
    channels = (op == "Conv2D" || op == "_FusedConv2D") ? f[3] : f[2] * f[3];
  }
  const auto [sh, sw] = SpatialAttr(n, "strides");
  const auto [dh, dw] = (op == "MaxPool" || op == "AvgPool") ? std::pair<std::int64_t, std::int64_t>{1, 1}
                                                             : SpatialAttr(n, "dilations");
  out.dtype = DataType::kFloat32;
  out.shape = {x.shape[0], SpatialOutput(n, x.shape[1], kh, sh, dh, 1), SpatialOutput(n, x.shape[2], kw, sw, dw, 2),
               channels};
  return {out};
}

/// Conv2DBackpropInput: the output size for the imported input (see the comment inside).
std::vector<StaticInfo> InferTransposedConv(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  RequireNhwc(n);
  out.dtype = DataType::kFloat32;
  out.shape = ConstIn(n, in, 0, "output_shape").AsInts();
  if (out.shape.size() != 4) Fail(n, "output_shape must have 4 values");
  // The constant was computed at export for the model's own input size. Imported at
  // another size (a recipe's smaller input), it no longer fits the input: the output is
  // then what TF gives for this input, in * stride (SAME) or (in - 1) * stride + k (VALID).
  const StaticInfo& x = In(n, in, 2);
  const auto [sh, sw] = SpatialAttr(n, "strides");
  const auto [dh, dw] = SpatialAttr(n, "dilations");
  const Shape filter = In(n, in, 1).shape;
  if (x.shape.size() == 4 && filter.size() == 4) {
    const bool same = n.String("padding", "VALID") == "SAME";
    for (int a = 1; a <= 2; ++a) {
      const std::int64_t stride = a == 1 ? sh : sw, k = (filter[a - 1] - 1) * (a == 1 ? dh : dw) + 1;
      const std::int64_t fits_from = same ? (x.shape[a] - 1) * stride + 1 : (x.shape[a] - 1) * stride + k;
      const std::int64_t fits_to = same ? x.shape[a] * stride : fits_from + stride - 1;
      if (out.shape[a] < fits_from || out.shape[a] > fits_to)
        out.shape[a] = same ? x.shape[a] * stride : (x.shape[a] - 1) * stride + k;
    }
    out.shape[0] = x.shape[0];
  }
  return {out};
}

/// A mean over constant axes, kept or dropped.
std::vector<StaticInfo> InferMean(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  const StaticInfo& x = In(n, in, 0);
  std::set<std::int64_t> axes;
  for (std::int64_t a : ConstIn(n, in, 1, "reduction_indices").AsInts())
    axes.insert(NormalizeAxis(n, a, static_cast<std::int64_t>(x.shape.size())));
  const bool keep = n.Bool("keep_dims", false);
  out.dtype = x.dtype;
  for (size_t k = 0; k < x.shape.size(); ++k) {
    if (!axes.count(static_cast<std::int64_t>(k))) out.shape.push_back(x.shape[k]);
    else if (keep) out.shape.push_back(1);
  }
  return {out};
}

/// 2-D matrix products, transposed as asked.
std::vector<StaticInfo> InferMatMul(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  const Shape& a = In(n, in, 0).shape;
  const Shape& b = In(n, in, 1).shape;
  if (a.size() != 2 || b.size() != 2) Fail(n, "operands must be 2-D, are " + ShapeString(a) + " and " + ShapeString(b));
  const bool ta = n.Bool("transpose_a", false), tb = n.Bool("transpose_b", false);
  const std::int64_t k_a = ta ? a[0] : a[1], k_b = tb ? b[1] : b[0];
  if (k_a != k_b) Fail(n, "inner dimensions differ: " + ShapeString(a) + " x " + ShapeString(b));
  out.dtype = DataType::kFloat32;
  out.shape = {ta ? a[1] : a[0], tb ? b[0] : b[1]};
  return {out};
}

/// Images resized to a constant size.
std::vector<StaticInfo> InferResize(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  const StaticInfo& x = In(n, in, 0);
  const auto size = ConstIn(n, in, 1, "size").AsInts();
  if (x.shape.size() != 4 || size.size() != 2) Fail(n, "expects a 4-D input and a size of 2 values");
  out.dtype = DataType::kFloat32;
  out.shape = {x.shape[0], size[0], size[1], x.shape[3]};
  return {out};
}

/// Channels moved into blocks of pixels.
std::vector<StaticInfo> InferDepthToSpace(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  RequireNhwc(n);
  const StaticInfo& x = In(n, in, 0);
  const std::int64_t b = n.Int("block_size", 0);
  if (x.shape.size() != 4 || b <= 0 || x.shape[3] % (b * b) != 0) Fail(n, "bad block_size or input shape");
  out = Like(x);
  out.shape = {x.shape[0], x.shape[1] * b, x.shape[2] * b, x.shape[3] / (b * b)};
  return {out};
}

// Conversion: the ONNX nodes, 4-D activations held NCHW.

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

/// A plain or depthwise convolution, with the fused bias and activation of the TF.js forms.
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

/// Conv2DBackpropInput as ConvTranspose, TF's output size kept by pads and output_padding.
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

/// MaxPool or AvgPool.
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

/// An elementwise activation, in the layout its input has.
Value Unary(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  const Tensor* alpha = n.op == "Prelu" ? &c.ConstInput(n, 1, "alpha") : nullptr;
  return c.Make(n, c.Activation(n, n.op, x.name, x.layout, alpha, n.name), x.layout);
}

/// MatMul and _FusedMatMul: Gemm for constant weights, else MatMul (+ Add for a bias).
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

/// Mean: GlobalAveragePool over the spatial axes of an image, else ReduceMean.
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

/// ResizeBilinear and ResizeNearestNeighbor to the inferred size, TF's pixel convention kept.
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

/// DepthToSpace in TF's channel order.
Value DepthToSpace(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  onnx::NodeProto& node = c.builder().AddNode("DepthToSpace", {c.AsNchw(x, n)}, n.name);
  SetAttr(node, "blocksize", n.Int("block_size", 0));
  SetAttr(node, "mode", std::string("DCR"));  // TF's channel order: (row, column, channel)
  return c.Make(n, OnnxGraphBuilder::Output(node), Layout::kNchw);
}

/// Conv2D and _FusedConv2D.
Value Conv(Converter& c, const TfjsNode& n) { return ConvLike(c, n, false); }
/// DepthwiseConv2dNative and FusedDepthwiseConv2dNative.
Value DepthwiseConv(Converter& c, const TfjsNode& n) { return ConvLike(c, n, true); }
/// MaxPool.
Value MaxPool(Converter& c, const TfjsNode& n) { return Pool(c, n, true); }
/// AvgPool.
Value AvgPool(Converter& c, const TfjsNode& n) { return Pool(c, n, false); }

}  // namespace

void RegisterNnOps(OpRules& rules) {
  AddOps(rules, {"Conv2D", "_FusedConv2D"}, {InferWindowed, Conv});
  AddOps(rules, {"DepthwiseConv2dNative", "FusedDepthwiseConv2dNative"}, {InferWindowed, DepthwiseConv});
  AddOps(rules, {"Conv2DBackpropInput"}, {InferTransposedConv, ConvTranspose});
  AddOps(rules, {"MaxPool"}, {InferWindowed, MaxPool});
  AddOps(rules, {"AvgPool"}, {InferWindowed, AvgPool});
  AddOps(rules, {"Relu", "Relu6", "Sigmoid", "Tanh", "Elu", "LeakyRelu", "Prelu", "Abs", "Exp", "Neg", "Sqrt"},
         {InferUnary, Unary});
  // Inferred, not converted: a graph that needs their values must be cut before them.
  AddOps(rules, {"Rsqrt", "Square"}, {InferUnary, nullptr});
  AddOps(rules, {"MatMul", "_FusedMatMul"}, {InferMatMul, MatMul});
  AddOps(rules, {"Mean"}, {InferMean, Mean});
  AddOps(rules, {"ResizeBilinear", "ResizeNearestNeighbor"}, {InferResize, Resize});
  AddOps(rules, {"DepthToSpace"}, {InferDepthToSpace, DepthToSpace});
}

}  // namespace tcap::dnn::detail
