#include "tools/model_import/constant_folding.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace tcap::dnn {
namespace {

using Shape = std::vector<std::int64_t>;

/// Advances a row-major multi-index over `dims`.
void Next(Shape& index, const Shape& dims) {
  for (int k = static_cast<int>(dims.size()) - 1; k >= 0; --k) {
    if (++index[k] < dims[k]) return;
    index[k] = 0;
  }
}

}  // namespace

Tensor CastTensor(const Tensor& t, DataType to) {
  Tensor out;
  out.dtype = to;
  out.shape = t.shape;
  const std::int64_t n = t.size();
  for (std::int64_t i = 0; i < n; ++i) {
    const double v = t.At(i);
    if (to == DataType::kFloat32) out.floats.push_back(static_cast<float>(v));
    else if (to == DataType::kBool) out.ints.push_back(v != 0);
    else out.ints.push_back(static_cast<std::int64_t>(v));
  }
  return out;
}

Tensor FoldBinary(const std::string& op, const Tensor& a, const Tensor& b, const Shape& out_shape) {
  const bool is_float = a.dtype == DataType::kFloat32 || b.dtype == DataType::kFloat32;
  std::function<double(double, double)> f;
  if (op == "Add" || op == "AddV2") f = [](double x, double y) { return x + y; };
  else if (op == "Sub") f = [](double x, double y) { return x - y; };
  else if (op == "Mul") f = [](double x, double y) { return x * y; };
  else if (op == "Maximum") f = [](double x, double y) { return std::max(x, y); };
  else if (op == "Minimum") f = [](double x, double y) { return std::min(x, y); };
  else if (op == "RealDiv" || op == "Div") {
    if (is_float) f = [](double x, double y) { return x / y; };
    else f = [](double x, double y) { return std::trunc(x / y); };
  } else if (op == "FloorDiv") f = [](double x, double y) { return std::floor(x / y); };
  else throw std::invalid_argument("FoldBinary: cannot fold " + op);
  Tensor out;
  out.dtype = is_float ? DataType::kFloat32 : a.dtype;
  out.shape = out_shape;
  const size_t rank = out_shape.size();
  auto strides = [&](const Shape& s) {  // broadcast strides of `s` against out_shape
    Shape st(rank, 0);
    std::int64_t stride = 1;
    for (size_t k = 0; k < s.size(); ++k) {
      st[rank - 1 - k] = s[s.size() - 1 - k] == 1 ? 0 : stride;
      stride *= s[s.size() - 1 - k];
    }
    return st;
  };
  const Shape sa = strides(a.shape), sb = strides(b.shape);
  const std::int64_t count = ElementCount(out_shape);
  Shape index(rank, 0);
  for (std::int64_t i = 0; i < count; ++i, Next(index, out_shape)) {
    std::int64_t ia = 0, ib = 0;
    for (size_t k = 0; k < rank; ++k) ia += index[k] * sa[k], ib += index[k] * sb[k];
    // Float: the double result of two float32 operands, rounded once, is TF's float32 result.
    if (is_float) out.floats.push_back(static_cast<float>(f(static_cast<float>(a.At(ia)), static_cast<float>(b.At(ib)))));
    else out.ints.push_back(static_cast<std::int64_t>(f(a.At(ia), b.At(ib))));
  }
  return out;
}

Tensor ConcatTensors(const std::vector<const Tensor*>& parts, std::int64_t axis, const Shape& out_shape) {
  Tensor out;
  out.dtype = parts.at(0)->dtype;
  out.shape = out_shape;
  std::int64_t outer = 1;
  for (std::int64_t k = 0; k < axis; ++k) outer *= out_shape[k];
  for (std::int64_t o = 0; o < outer; ++o) {
    for (const Tensor* p : parts) {
      std::int64_t inner = 1;
      for (size_t k = axis; k < p->shape.size(); ++k) inner *= p->shape[k];
      for (std::int64_t i = 0; i < inner; ++i) {
        if (out.dtype == DataType::kFloat32) out.floats.push_back(p->floats[o * inner + i]);
        else out.ints.push_back(p->ints[o * inner + i]);
      }
    }
  }
  return out;
}

Tensor SliceTensor(const Tensor& x, const Shape& starts, const Shape& steps, const Shape& counts, const Shape& out_shape) {
  Tensor t;
  t.dtype = x.dtype;
  t.shape = out_shape;
  const size_t rank = x.shape.size();
  Shape in_strides(rank, 1);
  for (int k = static_cast<int>(rank) - 2; k >= 0; --k) in_strides[k] = in_strides[k + 1] * x.shape[k + 1];
  const std::int64_t total = ElementCount(counts);
  Shape index(rank, 0);
  for (std::int64_t o = 0; o < total; ++o, Next(index, counts)) {
    std::int64_t src = 0;
    for (size_t k = 0; k < rank; ++k) src += (starts[k] + index[k] * steps[k]) * in_strides[k];
    if (t.dtype == DataType::kFloat32) t.floats.push_back(x.floats[src]);
    else t.ints.push_back(x.ints[src]);
  }
  return t;
}

}  // namespace tcap::dnn
