#include "tools/model_import/static_info.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "tools/model_import/constant_folding.h"
#include "tools/model_import/tf_padding.h"
#include "common/io/io_error.h"

namespace tcap::dnn {
namespace {

using Shape = std::vector<std::int64_t>;

[[noreturn]] void Fail(const TfjsNode& n, const std::string& what) { throw IoError(n.Where() + ": " + what); }

const StaticInfo& In(const TfjsNode& n, const std::vector<const StaticInfo*>& in, size_t i) {
  if (i >= in.size()) Fail(n, "expects at least " + std::to_string(i + 1) + " inputs, has " + std::to_string(in.size()));
  return *in[i];
}

/// The value of input i, which must be constant (a shape, an axis, an amount of padding).
const Tensor& ConstIn(const TfjsNode& n, const std::vector<const StaticInfo*>& in, size_t i, const char* what) {
  const StaticInfo& s = In(n, in, i);
  if (!s.value) Fail(n, std::string("input ") + std::to_string(i) + " (" + what + ") must be constant at a fixed input size");
  return *s.value;
}

std::int64_t NormalizeAxis(const TfjsNode& n, std::int64_t axis, std::int64_t rank) {
  const std::int64_t a = axis < 0 ? axis + rank : axis;
  if (a < 0 || a >= rank) Fail(n, "axis " + std::to_string(axis) + " out of range for rank " + std::to_string(rank));
  return a;
}

StaticInfo Like(const StaticInfo& s) {
  StaticInfo out;
  out.dtype = s.dtype;
  out.shape = s.shape;
  return out;
}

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

void RequireNhwc(const TfjsNode& n) {
  const std::string format = n.String("data_format", "NHWC");
  if (format != "NHWC") Fail(n, "data_format " + format + " is not supported (TF.js graphs are NHWC)");
}

const std::set<std::string> kUnary = {"Relu", "Relu6", "Sigmoid", "Tanh", "Elu", "LeakyRelu", "Prelu",
                                      "Abs", "Exp", "Neg", "Sqrt", "Rsqrt", "Square"};
const std::set<std::string> kBinary = {"Add", "AddV2", "Sub", "Mul", "RealDiv", "Div", "FloorDiv", "Maximum", "Minimum",
                                       "BiasAdd"};

}  // namespace

std::pair<std::int64_t, std::int64_t> SpatialAttr(const TfjsNode& n, const std::string& key) {
  const auto v = n.Ints(key);
  if (v.empty()) return {1, 1};
  if (v.size() != 4 || v[0] != 1 || v[3] != 1) Fail(n, key + " must be [1,h,w,1] (NHWC)");
  return {v[1], v[2]};
}

std::vector<std::int64_t> BroadcastShapes(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
  const size_t rank = std::max(a.size(), b.size());
  Shape out(rank);
  for (size_t k = 0; k < rank; ++k) {
    const std::int64_t da = k < a.size() ? a[a.size() - 1 - k] : 1, db = k < b.size() ? b[b.size() - 1 - k] : 1;
    if (da != db && da != 1 && db != 1)
      throw std::invalid_argument("shapes " + ShapeString(a) + " and " + ShapeString(b) + " do not broadcast");
    out[rank - 1 - k] = da == 1 ? db : da;
  }
  return out;
}

namespace {

/// What InferStaticInfo needs of one node.
struct InferInputs {
  const TfjsGraphModel& model;
  const TfjsNode& node;
  const std::vector<const StaticInfo*>& inputs;
  const std::vector<std::int64_t>& placeholder_shape;
};
using InferFn = std::vector<StaticInfo> (*)(const InferInputs&);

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

/// Every supported op's inference, by op name: the importer's list of what it can read.
const std::map<std::string, InferFn>& Inferences() {
  static const std::map<std::string, InferFn> registry = [] {
    std::map<std::string, InferFn> r;
    auto add = [&r](std::initializer_list<std::string> ops, InferFn fn) {
      for (const std::string& op : ops) r.emplace(op, fn);
    };
    add({"Const"}, InferConst);
    add({"Placeholder"}, InferPlaceholder);
    add({"Identity", "StopGradient", "Snapshot"}, InferIdentity);
    add({"Cast"}, InferCast);
    add({"Shape", "Size"}, InferShapeOrSize);
    add({"StridedSlice"}, InferStridedSlice);
    add({"Pack"}, InferPack);
    add({"Unpack"}, InferUnpack);
    add({"Reshape", "Squeeze", "ExpandDims"}, InferReshape);
    add({"ConcatV2"}, InferConcat);
    for (const std::string& op : kBinary) add({op}, InferBinary);
    add({"SquaredDifference"}, InferBinary);
    add({"AddN"}, InferAddN);
    for (const std::string& op : kUnary) add({op}, InferUnary);
    add({"Conv2D", "_FusedConv2D", "DepthwiseConv2dNative", "FusedDepthwiseConv2dNative", "MaxPool", "AvgPool"}, InferWindowed);
    add({"Conv2DBackpropInput"}, InferTransposedConv);
    add({"Mean"}, InferMean);
    add({"MatMul", "_FusedMatMul"}, InferMatMul);
    add({"ResizeBilinear", "ResizeNearestNeighbor"}, InferResize);
    add({"DepthToSpace"}, InferDepthToSpace);
    add({"Pad", "PadV2", "MirrorPad"}, InferPad);
    return r;
  }();
  return registry;
}

}  // namespace

std::vector<StaticInfo> InferStaticInfo(const TfjsGraphModel& model, const TfjsNode& n,
                                        const std::vector<const StaticInfo*>& in,
                                        const std::vector<std::int64_t>& placeholder_shape) {
  const auto it = Inferences().find(n.op);
  if (it == Inferences().end())
    Fail(n, "op not supported by the importer; cut the graph before it (the recipe's outputs in models/recipes.json)");
  return it->second(InferInputs{model, n, in, placeholder_shape});
}

}  // namespace tcap::dnn
