#pragma once
/// @file The dense tensor the model importer passes around: weights decoded from a TF.js
/// weightsManifest, constants folded at conversion time and ONNX initializers.

#include <cstdint>
#include <string>
#include <vector>

namespace tcap::dnn {

/// Element type of a Tensor (the TF dtypes the importer meets in graph models).
enum class DataType { kFloat32, kInt32, kBool };

/// "float32", "int32" or "bool": the names TF.js uses in weightsManifest.
std::string DataTypeName(DataType type);

/// Number of elements of a tensor of `shape` (1 for a scalar, shape {}).
/// @throws std::invalid_argument on a negative dimension.
std::int64_t ElementCount(const std::vector<std::int64_t>& shape);

/// "[1,224,224,3]": shapes in error messages and in `tcap models import` output.
std::string ShapeString(const std::vector<std::int64_t>& shape);

/// A dense, row-major (C order) tensor. Float tensors keep their values in `floats`; int32
/// and bool tensors in `ints` (int64 so that folded shape arithmetic cannot overflow).
struct Tensor {
  DataType dtype = DataType::kFloat32;
  std::vector<std::int64_t> shape;
  std::vector<float> floats;
  std::vector<std::int64_t> ints;

  /// A float tensor; `values.size()` must equal ElementCount(shape).
  static Tensor Floats(std::vector<std::int64_t> shape, std::vector<float> values);
  /// An int32 tensor; `values.size()` must equal ElementCount(shape).
  static Tensor Ints(std::vector<std::int64_t> shape, std::vector<std::int64_t> values);

  /// ElementCount(shape).
  std::int64_t size() const { return ElementCount(shape); }
  /// Element `i` (flat index) as a double, whatever the dtype.
  double At(std::int64_t i) const;
  /// The values as int64 (floats truncated toward zero): for folded shape tensors.
  std::vector<std::int64_t> AsInts() const;
};

/// `t` with its axes permuted: result axis k is input axis perm[k] (numpy's transpose).
/// @throws std::invalid_argument when perm is not a permutation of t's axes.
Tensor Transpose(const Tensor& t, const std::vector<int>& perm);

}  // namespace tcap::dnn
