#include "tools/model_import/tensor.h"

#include <stdexcept>

namespace tcap::dnn {

std::string DataTypeName(DataType type) {
  switch (type) {
    case DataType::kFloat32: return "float32";
    case DataType::kInt32: return "int32";
    case DataType::kBool: return "bool";
  }
  return "?";
}

std::int64_t ElementCount(const std::vector<std::int64_t>& shape) {
  std::int64_t n = 1;
  for (std::int64_t d : shape) {
    if (d < 0) throw std::invalid_argument("tensor shape " + ShapeString(shape) + " has a negative dimension");
    n *= d;
  }
  return n;
}

std::string ShapeString(const std::vector<std::int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(shape[i]);
  }
  return s + "]";
}

Tensor Tensor::Floats(std::vector<std::int64_t> shape, std::vector<float> values) {
  if (static_cast<std::int64_t>(values.size()) != ElementCount(shape))
    throw std::invalid_argument("Tensor::Floats: " + std::to_string(values.size()) + " values for shape " +
                                ShapeString(shape));
  Tensor t;
  t.dtype = DataType::kFloat32;
  t.shape = std::move(shape);
  t.floats = std::move(values);
  return t;
}

Tensor Tensor::Ints(std::vector<std::int64_t> shape, std::vector<std::int64_t> values) {
  if (static_cast<std::int64_t>(values.size()) != ElementCount(shape))
    throw std::invalid_argument("Tensor::Ints: " + std::to_string(values.size()) + " values for shape " +
                                ShapeString(shape));
  Tensor t;
  t.dtype = DataType::kInt32;
  t.shape = std::move(shape);
  t.ints = std::move(values);
  return t;
}

double Tensor::At(std::int64_t i) const {
  return dtype == DataType::kFloat32 ? static_cast<double>(floats.at(i)) : static_cast<double>(ints.at(i));
}

std::vector<std::int64_t> Tensor::AsInts() const {
  if (dtype != DataType::kFloat32) return ints;
  return std::vector<std::int64_t>(floats.begin(), floats.end());
}

Tensor Transpose(const Tensor& t, const std::vector<int>& perm) {
  const size_t rank = t.shape.size();
  std::vector<bool> seen(rank, false);
  if (perm.size() != rank) throw std::invalid_argument("Transpose: permutation rank differs from " + ShapeString(t.shape));
  for (int p : perm) {
    if (p < 0 || p >= static_cast<int>(rank) || seen[p])
      throw std::invalid_argument("Transpose: not a permutation of the axes of " + ShapeString(t.shape));
    seen[p] = true;
  }
  std::vector<std::int64_t> out_shape(rank), in_strides(rank, 1);
  for (int k = static_cast<int>(rank) - 2; k >= 0; --k) in_strides[k] = in_strides[k + 1] * t.shape[k + 1];
  for (size_t k = 0; k < rank; ++k) out_shape[k] = t.shape[perm[k]];
  Tensor out = t;
  out.shape = out_shape;
  const std::int64_t n = t.size();
  std::vector<std::int64_t> index(rank, 0);  // index in the output
  for (std::int64_t o = 0; o < n; ++o) {
    std::int64_t src = 0;
    for (size_t k = 0; k < rank; ++k) src += index[k] * in_strides[perm[k]];
    if (t.dtype == DataType::kFloat32) out.floats[o] = t.floats[src];
    else out.ints[o] = t.ints[src];
    for (int k = static_cast<int>(rank) - 1; k >= 0; --k) {
      if (++index[k] < out_shape[k]) break;
      index[k] = 0;
    }
  }
  return out;
}

}  // namespace tcap::dnn
