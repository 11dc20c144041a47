// Converters of the tensor plumbing: the image input, identities and casts, elementwise
// arithmetic with layout-aware constants, AddN, reshapes (with chain collapsing), Concat, Pad.

#include "tools/model_import/converter.h"
#include "common/io/io_error.h"

namespace tcap::dnn::detail {
namespace {

Value Placeholder(Converter& c, const TfjsNode& n) {
  const std::vector<std::int64_t>& s = c.Info(n).shape;  // [1, H, W, C]
  // An int32 image (MoveNet) becomes a float input of the same integer values: the Cast
  // that follows it is dropped.
  c.builder().AddInput(c.options().input_name, {s[0], s[3], s[1], s[2]});
  Value v = c.Make(n, c.options().input_name, Layout::kNchw);
  return v;
}

Value Alias(Converter& c, const TfjsNode& n) {
  Value v = c.Emit(n.inputs.at(0));
  if (n.op == "Cast") {
    const TensorName& src = n.inputs[0];
    const bool from_float = c.Info(src).dtype == DataType::kFloat32;
    const bool to_float = n.Type("DstT", "DT_FLOAT") == "DT_FLOAT";
    if (!to_float || (!from_float && v.name != c.options().input_name))
      throw IoError(n.Where() + ": only float casts and the cast of the image input are supported");
  }
  return v;
}

Value Binary(Converter& c, const TfjsNode& n) {
  static const std::map<std::string, std::string> kOnnx = {
      {"Add", "Add"},     {"AddV2", "Add"}, {"BiasAdd", "Add"},   {"Sub", "Sub"},    {"Mul", "Mul"},
      {"RealDiv", "Div"}, {"Div", "Div"},   {"Maximum", "Max"}, {"Minimum", "Min"}};
  const std::string& op = kOnnx.at(n.op);
  const bool nchw = c.AnyNchwInput(n, 0, 2);
  size_t lhs = 0, rhs = 1;
  // OpenCV's importer turns "tensor op constant" into a Scale/Shift layer; keep constants second.
  const bool commutative = op == "Add" || op == "Mul" || op == "Max" || op == "Min";
  if (commutative && c.IsConstInput(n, 0) && !c.IsConstInput(n, 1)) std::swap(lhs, rhs);
  const std::string a = c.Operand(n, lhs, nchw), b = c.Operand(n, rhs, nchw);
  return c.Make(n, OnnxGraphBuilder::Output(c.builder().AddNode(op, {a, b}, n.name)), nchw ? Layout::kNchw : Layout::kTf);
}

Value AddN(Converter& c, const TfjsNode& n) {
  const bool nchw = c.AnyNchwInput(n, 0, n.inputs.size());
  std::string sum = c.Operand(n, 0, nchw);
  for (size_t i = 1; i < n.inputs.size(); ++i) {
    const std::string base = i + 1 == n.inputs.size() ? n.name : n.name + "/add" + std::to_string(i);
    sum = OnnxGraphBuilder::Output(c.builder().AddNode("Add", {sum, c.Operand(n, i, nchw)}, base));
  }
  return c.Make(n, sum, nchw ? Layout::kNchw : Layout::kTf);
}

/// Reshape, Squeeze, ExpandDims and a one-element Unpack: a new shape for the same elements
/// in TF order. A chain of them that returns to the shape it started from is removed
/// (OpenCV 4.6 crashes on such non-4-D chains at MoveNet's input).
Value Reshape(Converter& c, const TfjsNode& n) {
  if (n.op == "Unpack") {
    const std::vector<std::int64_t>& in = c.Info(n.inputs.at(0)).shape;
    std::int64_t axis = n.Int("axis", 0);
    axis = axis < 0 ? axis + static_cast<std::int64_t>(in.size()) : axis;
    if (axis < 0 || axis >= static_cast<std::int64_t>(in.size()) || in[axis] != 1)
      throw IoError(n.Where() + ": Unpack into several tensors is not supported; cut before it");
  }
  const Value& x = c.Emit(n.inputs.at(0));
  const std::vector<std::int64_t>& target = c.Info(n).shape;
  const Value& base = x.reshape_base.empty() ? x : c.Emitted(x.reshape_base);
  if (base.shape == target) return base;
  const std::string shape = c.Constant(Tensor::Ints({static_cast<std::int64_t>(target.size())}, target), n.name + "/shape");
  Value v = c.Make(n, OnnxGraphBuilder::Output(c.builder().AddNode("Reshape", {c.AsTf(base), shape}, n.name)), Layout::kTf);
  v.reshape_base = base.key;
  return v;
}

Value Concat(Converter& c, const TfjsNode& n) {
  const size_t count = n.inputs.size() - 1;
  const std::vector<std::int64_t>& shape = c.Info(n).shape;
  const auto rank = static_cast<std::int64_t>(shape.size());
  std::int64_t axis = c.ConstInput(n, count, "axis").AsInts().at(0);
  axis = axis < 0 ? axis + rank : axis;
  const bool nchw = rank == 4 && c.AnyNchwInput(n, 0, count);
  std::vector<std::string> inputs;
  for (size_t i = 0; i < count; ++i) {
    if (c.IsConstInput(n, i)) {
      const Tensor& t = c.ConstInput(n, i, "value");
      inputs.push_back(c.Constant(nchw ? Transpose(t, {0, 3, 1, 2}) : t, n.inputs[i].node));
    } else {
      const Value& v = c.Emit(n.inputs[i]);
      inputs.push_back(nchw ? c.AsNchw(v, n) : c.AsTf(v));
    }
  }
  static const std::int64_t kNhwcToNchw[4] = {0, 2, 3, 1};
  onnx::NodeProto& node = c.builder().AddNode("Concat", inputs, n.name);
  SetAttr(node, "axis", nchw ? kNhwcToNchw[axis] : axis);
  return c.Make(n, OnnxGraphBuilder::Output(node), nchw ? Layout::kNchw : Layout::kTf);
}

Value Pad(Converter& c, const TfjsNode& n) {
  const Value& x = c.Emit(n.inputs.at(0));
  const std::vector<std::int64_t> p = c.ConstInput(n, 1, "paddings").AsInts();  // [rank, 2] in TF axis order
  const size_t rank = x.shape.size();
  const bool nchw = x.layout == Layout::kNchw;
  std::vector<std::int64_t> pads(2 * rank);
  for (size_t k = 0; k < rank; ++k) {
    static const size_t kNchwToNhwc[4] = {0, 3, 1, 2};
    const size_t tf_axis = nchw ? kNchwToNhwc[k] : k;
    pads[k] = p[2 * tf_axis];
    pads[rank + k] = p[2 * tf_axis + 1];
  }
  std::vector<std::string> inputs = {x.name, c.Constant(Tensor::Ints({static_cast<std::int64_t>(2 * rank)}, pads), n.name + "/pads")};
  std::string mode = "constant";
  if (n.op == "PadV2") inputs.push_back(c.Constant(c.ConstInput(n, 2, "constant_values"), n.name + "/value"));
  if (n.op == "MirrorPad") {
    const std::string m = n.String("mode", "REFLECT");
    if (m != "REFLECT") throw IoError(n.Where() + ": MirrorPad mode " + m + " has no ONNX equivalent");
    mode = "reflect";
  }
  onnx::NodeProto& node = c.builder().AddNode("Pad", inputs, n.name);
  SetAttr(node, "mode", mode);
  return c.Make(n, OnnxGraphBuilder::Output(node), x.layout);
}

}  // namespace

void RegisterTensorOps(std::map<std::string, OpConverter>& ops) {
  ops["Placeholder"] = Placeholder;
  for (const char* op : {"Identity", "StopGradient", "Snapshot", "Cast"}) ops[op] = Alias;
  for (const char* op : {"Add", "AddV2", "BiasAdd", "Sub", "Mul", "RealDiv", "Div", "Maximum", "Minimum"}) ops[op] = Binary;
  ops["AddN"] = AddN;
  for (const char* op : {"Reshape", "Squeeze", "ExpandDims", "Unpack"}) ops[op] = Reshape;
  ops["ConcatV2"] = Concat;
  for (const char* op : {"Pad", "PadV2", "MirrorPad"}) ops[op] = Pad;
}

}  // namespace tcap::dnn::detail
