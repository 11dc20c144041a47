// The tensor plumbing: constants and the image input, identities and casts, the shape
// arithmetic that folds into constants (Shape, StridedSlice, Pack...), elementwise arithmetic
// with layout-aware constants, AddN, reshapes (with chain collapsing), Concat, Pad. Each op's
// static inference (TF semantics, folded values) and its ONNX converter, registered side by side.

#include <algorithm>
#include <stdexcept>

#include "tools/model_import/constant_folding.h"
#include "tools/model_import/converter.h"
#include "tools/model_import/op_rules.h"
#include "common/io/io_error.h"

namespace tcap::dnn::detail {
namespace {

using Shape = std::vector<std::int64_t>;

// Inference: output shapes, and values where the inputs are constant.

/// The importer's dtype of a TF type attribute. @throws IoError naming the node for another.
DataType ParseDtype(const TfjsNode& n, const std::string& tf_type) {
  if (tf_type == "DT_FLOAT") return DataType::kFloat32;
  if (tf_type == "DT_INT32" || tf_type == "DT_INT64") return DataType::kInt32;
  if (tf_type == "DT_BOOL") return DataType::kBool;
  Fail(n, "unsupported dtype " + tf_type);
}

/// Same values, new shape (row-major data is unchanged by a reshape).
Tensor Reshaped(Tensor t, Shape shape) {
  t.shape = std::move(shape);
  return t;
}

/// TF StridedSlice without ellipsis or new-axis masks: output shape and, for a constant
/// input, its value.
StaticInfo StridedSlice(const TfjsNode& n, const std::vector<const StaticInfo*>& in) {
  const StaticInfo& x = In(n, in, 0);
  const auto begin = ConstIn(n, in, 1, "begin").AsInts();
  const auto end = ConstIn(n, in, 2, "end").AsInts();
  const auto strides = ConstIn(n, in, 3, "strides").AsInts();
  if (n.Int("ellipsis_mask", 0) != 0 || n.Int("new_axis_mask", 0) != 0)
    Fail(n, "ellipsis_mask/new_axis_mask are not supported");
  const std::int64_t begin_mask = n.Int("begin_mask", 0), end_mask = n.Int("end_mask", 0),
                     shrink = n.Int("shrink_axis_mask", 0);
  const size_t rank = x.shape.size();
  if (begin.size() > rank || begin.size() != end.size() || begin.size() != strides.size())
    Fail(n, "begin/end/strides do not match the input rank");
  Shape starts(rank, 0), steps(rank, 1), counts = x.shape, out_shape;
  for (size_t i = 0; i < rank; ++i) {
    const std::int64_t dim = x.shape[i];
    if (i >= begin.size()) {
      out_shape.push_back(dim);
      continue;
    }
    const std::int64_t s = strides[i];
    if (s == 0) Fail(n, "stride 0");
    std::int64_t b = begin[i], e = end[i];
    if (shrink & (1LL << i)) {
      b = b < 0 ? b + dim : b;
      if (b < 0 || b >= dim) Fail(n, "shrink index out of range");
      starts[i] = b, steps[i] = 1, counts[i] = 1;
      continue;
    }
    auto clamp = [&](std::int64_t v) {
      v = v < 0 ? v + dim : v;
      return s > 0 ? std::clamp<std::int64_t>(v, 0, dim) : std::clamp<std::int64_t>(v, -1, dim - 1);
    };
    b = (begin_mask & (1LL << i)) ? (s > 0 ? 0 : dim - 1) : clamp(b);
    e = (end_mask & (1LL << i)) ? (s > 0 ? dim : -1) : clamp(e);
    const std::int64_t count = s > 0 ? std::max<std::int64_t>(0, (e - b + s - 1) / s)
                                     : std::max<std::int64_t>(0, (b - e - s - 1) / -s);
    starts[i] = b, steps[i] = s, counts[i] = count;
    out_shape.push_back(count);
  }
  StaticInfo out;
  out.dtype = x.dtype;
  out.shape = out_shape;
  if (x.value) out.value = SliceTensor(*x.value, starts, steps, counts, out_shape);
  return out;
}

/// A weight of the model: its value.
std::vector<StaticInfo> InferConst(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const TfjsGraphModel& model = node_inputs.model;
  StaticInfo out;
  const Tensor* w = model.FindWeight(n.name);
  if (!w) Fail(n, "no weight of that name in the weightsManifest (the model.json and .bin disagree)");
  out.dtype = w->dtype, out.shape = w->shape, out.value = *w;
  return {out};
}

/// The input: the recipe's shape.
std::vector<StaticInfo> InferPlaceholder(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<std::int64_t>& placeholder_shape = node_inputs.placeholder_shape;
  StaticInfo out;
  out.dtype = ParseDtype(n, n.Type("dtype", "DT_FLOAT"));
  out.shape = placeholder_shape;
  return {out};
}

/// Identities pass their input on.
std::vector<StaticInfo> InferIdentity(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  return {In(n, in, 0)};
}

/// The input in another type (folded when constant).
std::vector<StaticInfo> InferCast(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  const StaticInfo& x = In(n, in, 0);
  out = Like(x);
  out.dtype = ParseDtype(n, n.Type("DstT", "DT_FLOAT"));
  if (x.value) out.value = CastTensor(*x.value, out.dtype);
  return {out};
}

/// The input's shape or element count, always constant.
std::vector<StaticInfo> InferShapeOrSize(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  const std::string& op = n.op;
  StaticInfo out;
  const Shape& s = In(n, in, 0).shape;
  out.dtype = DataType::kInt32;
  out.shape = op == "Shape" ? Shape{static_cast<std::int64_t>(s.size())} : Shape{};
  out.value = op == "Shape" ? Tensor::Ints(out.shape, s) : Tensor::Ints({}, {ElementCount(s)});
  return {out};
}

/// See StridedSlice.
std::vector<StaticInfo> InferStridedSlice(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  return {StridedSlice(n, in)};
}

/// Inputs stacked along a new axis (folded when all are constant).
std::vector<StaticInfo> InferPack(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  const StaticInfo& first = In(n, in, 0);
  const auto rank = static_cast<std::int64_t>(first.shape.size());
  const std::int64_t axis = NormalizeAxis(n, n.Int("axis", 0), rank + 1);
  out = Like(first);
  out.shape.insert(out.shape.begin() + axis, static_cast<std::int64_t>(in.size()));
  bool all_const = true;
  std::vector<const Tensor*> parts;
  std::vector<Tensor> expanded;
  for (const StaticInfo* s : in) {
    if (s->shape != first.shape) Fail(n, "inputs of different shapes");
    all_const = all_const && s->value.has_value();
  }
  if (all_const) {
    // Pack = ExpandDims(axis) of each input, then Concat(axis).
    for (const StaticInfo* s : in) {
      Shape e = s->shape;
      e.insert(e.begin() + axis, 1);
      expanded.push_back(Reshaped(*s->value, e));
    }
    for (const Tensor& t : expanded) parts.push_back(&t);
    out.value = ConcatTensors(parts, axis, out.shape);
  }
  return {out};
}

/// One output per slice along an axis (folded when constant).
std::vector<StaticInfo> InferUnpack(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  const StaticInfo& x = In(n, in, 0);
  const std::int64_t axis = NormalizeAxis(n, n.Int("axis", 0), static_cast<std::int64_t>(x.shape.size()));
  const std::int64_t num = x.shape[axis];
  std::vector<StaticInfo> outs;
  for (std::int64_t k = 0; k < num; ++k) {
    StaticInfo o = Like(x);
    o.shape.erase(o.shape.begin() + axis);
    if (x.value) {
      std::int64_t outer = 1, inner = 1;
      for (std::int64_t d = 0; d < axis; ++d) outer *= x.shape[d];
      for (size_t d = axis + 1; d < x.shape.size(); ++d) inner *= x.shape[d];
      Tensor t;
      t.dtype = x.dtype, t.shape = o.shape;
      for (std::int64_t a = 0; a < outer; ++a)
        for (std::int64_t i = 0; i < inner; ++i) {
          const std::int64_t src = (a * num + k) * inner + i;
          if (t.dtype == DataType::kFloat32) t.floats.push_back(x.value->floats[src]);
          else t.ints.push_back(x.value->ints[src]);
        }
      o.value = std::move(t);
    }
    outs.push_back(std::move(o));
  }
  return outs;
}

/// Reshape, Squeeze and ExpandDims: the same elements in another shape.
std::vector<StaticInfo> InferReshape(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  const std::string& op = n.op;
  StaticInfo out;
  const StaticInfo& x = In(n, in, 0);
  Shape shape;
  if (op == "Reshape") {
    shape = ConstIn(n, in, 1, "shape").AsInts();
    std::int64_t known = 1, unknown = -1;
    for (size_t k = 0; k < shape.size(); ++k) {
      if (shape[k] == -1) unknown = static_cast<std::int64_t>(k);
      else known *= shape[k];
    }
    if (unknown >= 0 && known > 0) shape[unknown] = ElementCount(x.shape) / known;
  } else if (op == "Squeeze") {
    const auto dims = n.Ints("squeeze_dims");
    std::set<std::int64_t> drop;
    for (std::int64_t d : dims) drop.insert(NormalizeAxis(n, d, static_cast<std::int64_t>(x.shape.size())));
    for (size_t k = 0; k < x.shape.size(); ++k) {
      const bool squeeze = dims.empty() ? x.shape[k] == 1 : drop.count(static_cast<std::int64_t>(k)) > 0;
      if (squeeze && x.shape[k] != 1) Fail(n, "squeezes axis " + std::to_string(k) + " of size " + std::to_string(x.shape[k]));
      if (!squeeze) shape.push_back(x.shape[k]);
    }
  } else {
    const auto dim = ConstIn(n, in, 1, "dim").AsInts();
    if (dim.size() != 1) Fail(n, "dim must be a scalar");
    shape = x.shape;
    shape.insert(shape.begin() + NormalizeAxis(n, dim[0], static_cast<std::int64_t>(x.shape.size()) + 1), 1);
  }
  if (ElementCount(shape) != ElementCount(x.shape))
    Fail(n, "reshapes " + ShapeString(x.shape) + " to " + ShapeString(shape));
  out = Like(x);
  out.shape = shape;
  if (x.value) out.value = Reshaped(*x.value, shape);
  return {out};
}

/// Inputs joined along an axis (folded when all are constant).
std::vector<StaticInfo> InferConcat(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  if (in.size() < 2) Fail(n, "needs inputs and an axis");
  const std::int64_t rank = static_cast<std::int64_t>(in[0]->shape.size());
  const auto axis_v = ConstIn(n, in, in.size() - 1, "axis").AsInts();
  const std::int64_t axis = NormalizeAxis(n, axis_v.at(0), rank);
  out = Like(*in[0]);
  out.shape[axis] = 0;
  bool all_const = true;
  std::vector<const Tensor*> parts;
  for (size_t i = 0; i + 1 < in.size(); ++i) {
    const Shape& s = in[i]->shape;
    for (std::int64_t k = 0; k < rank; ++k)
      if (k != axis && s.at(k) != in[0]->shape[k]) Fail(n, "inputs of incompatible shapes");
    out.shape[axis] += s[axis];
    all_const = all_const && in[i]->value.has_value();
    if (in[i]->value) parts.push_back(&*in[i]->value);
  }
  if (all_const) out.value = ConcatTensors(parts, axis, out.shape);
  return {out};
}

/// Elementwise arithmetic with broadcasting (folded when both sides are constant).
std::vector<StaticInfo> InferBinary(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  const std::string& op = n.op;
  StaticInfo out;
  const StaticInfo& a = In(n, in, 0);
  const StaticInfo& b = In(n, in, 1);
  out.dtype = a.dtype;
  try {
    out.shape = BroadcastShapes(a.shape, b.shape);
  } catch (const std::invalid_argument& e) {
    Fail(n, e.what());
  }
  if (a.value && b.value && op != "BiasAdd" && op != "SquaredDifference") out.value = FoldBinary(n.op, *a.value, *b.value, out.shape);
  return {out};
}

/// The sum of inputs of one shape.
std::vector<StaticInfo> InferAddN(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  out = Like(In(n, in, 0));
  for (const StaticInfo* s : in)
    if (s->shape != out.shape) Fail(n, "inputs of different shapes");
  return {out};
}

/// Constant padding per axis.
std::vector<StaticInfo> InferPad(const InferInputs& node_inputs) {
  const TfjsNode& n = node_inputs.node;
  const std::vector<const StaticInfo*>& in = node_inputs.inputs;
  StaticInfo out;
  const StaticInfo& x = In(n, in, 0);
  const auto pads = ConstIn(n, in, 1, "paddings").AsInts();
  if (pads.size() != 2 * x.shape.size()) Fail(n, "paddings must be [rank, 2]");
  out = Like(x);
  for (size_t k = 0; k < x.shape.size(); ++k) out.shape[k] += pads[2 * k] + pads[2 * k + 1];
  return {out};
}

// Conversion: the ONNX nodes of the ops whose values are not constant.

/// The image input, NCHW float.
Value Placeholder(Converter& c, const TfjsNode& n) {
  const std::vector<std::int64_t>& s = c.Info(n).shape;  // [1, H, W, C]
  // An int32 image (MoveNet) becomes a float input of the same integer values: the Cast
  // that follows it is dropped.
  c.builder().AddInput(c.options().input_name, {s[0], s[3], s[1], s[2]});
  Value v = c.Make(n, c.options().input_name, Layout::kNchw);
  return v;
}

/// Identities and casts pass their input on: only float casts and the image input's cast
/// (int32 in MoveNet, float in ONNX) are supported.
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

/// Elementwise arithmetic, in NCHW when an operand is.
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

/// AddN as a chain of Adds.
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

/// ConcatV2, along the NCHW axis when an input is NCHW.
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

/// Pad, PadV2 (constant value) and MirrorPad (REFLECT), pads in the input's layout.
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

void RegisterTensorOps(OpRules& rules) {
  // Folded only: a Const is always a value, Shape and Size always are at a fixed input size,
  // and StridedSlice and Pack carry shape arithmetic; met with a non-constant input, they
  // are unsupported.
  AddOps(rules, {"Const"}, {InferConst, nullptr});
  AddOps(rules, {"Shape", "Size"}, {InferShapeOrSize, nullptr});
  AddOps(rules, {"StridedSlice"}, {InferStridedSlice, nullptr});
  AddOps(rules, {"Pack"}, {InferPack, nullptr});
  AddOps(rules, {"Placeholder"}, {InferPlaceholder, Placeholder});
  AddOps(rules, {"Identity", "StopGradient", "Snapshot"}, {InferIdentity, Alias});
  AddOps(rules, {"Cast"}, {InferCast, Alias});
  AddOps(rules, {"Add", "AddV2", "BiasAdd", "Sub", "Mul", "RealDiv", "Div", "Maximum", "Minimum"}, {InferBinary, Binary});
  // Inferred, not converted: FloorDiv folds shape arithmetic; neither has an ONNX form here.
  AddOps(rules, {"FloorDiv", "SquaredDifference"}, {InferBinary, nullptr});
  AddOps(rules, {"AddN"}, {InferAddN, AddN});
  AddOps(rules, {"Reshape", "Squeeze", "ExpandDims"}, {InferReshape, Reshape});
  AddOps(rules, {"Unpack"}, {InferUnpack, Reshape});  // a one-element Unpack only
  AddOps(rules, {"ConcatV2"}, {InferConcat, Concat});
  AddOps(rules, {"Pad", "PadV2", "MirrorPad"}, {InferPad, Pad});
}

}  // namespace tcap::dnn::detail
