#include "tools/model_import/tfjs_weights.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "common/io/io_error.h"

namespace tcap::dnn {
namespace {

int StoredElementBytes(const WeightSpec& spec) {
  if (spec.quantization) return spec.quantization->dtype == "uint8" ? 1 : 2;
  return spec.dtype == DataType::kBool ? 1 : 4;
}

template <typename T>
T ReadLittleEndian(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // x86-64 and aarch64 are little-endian, like the format
  static_assert(std::endian::native == std::endian::little, "TF.js weights are little-endian");
  return v;
}

}  // namespace

WeightSpec ParseWeightSpec(const nlohmann::json& entry, const std::string& where) {
  WeightSpec spec;
  if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string())
    throw IoError(where + ": weightsManifest entry without a \"name\": " + entry.dump().substr(0, 80));
  spec.name = entry["name"].get<std::string>();
  const std::string what = where + ": weight \"" + spec.name + "\": ";
  if (!entry.contains("shape") || !entry["shape"].is_array()) throw IoError(what + "no \"shape\" array");
  for (const auto& d : entry["shape"]) {
    if (!d.is_number_integer() || d.get<std::int64_t>() < 0) throw IoError(what + "bad dimension " + d.dump());
    spec.shape.push_back(d.get<std::int64_t>());
  }
  const std::string dtype = entry.value("dtype", "");
  if (dtype == "float32") spec.dtype = DataType::kFloat32;
  else if (dtype == "int32") spec.dtype = DataType::kInt32;
  else if (dtype == "bool") spec.dtype = DataType::kBool;
  else throw IoError(what + "unsupported dtype \"" + dtype + "\" (expected float32, int32 or bool)");
  if (entry.contains("quantization")) {
    const auto& q = entry["quantization"];
    WeightQuantization quant;
    quant.dtype = q.value("dtype", "");
    if (quant.dtype == "uint8" || quant.dtype == "uint16") {
      if (!q.contains("scale") || !q.contains("min") || !q["scale"].is_number() || !q["min"].is_number())
        throw IoError(what + quant.dtype + " quantization needs numeric \"scale\" and \"min\"");
      quant.scale = q["scale"].get<double>();
      quant.min = q["min"].get<double>();
    } else if (quant.dtype == "float16") {
      if (spec.dtype != DataType::kFloat32) throw IoError(what + "float16 quantization of a " + dtype + " weight");
    } else {
      throw IoError(what + "unsupported quantization dtype \"" + quant.dtype + "\" (expected float16, uint8 or uint16)");
    }
    if (spec.dtype == DataType::kBool) throw IoError(what + "quantized bool weight");
    spec.quantization = quant;
  }
  return spec;
}

std::int64_t WeightByteSize(const WeightSpec& spec) { return ElementCount(spec.shape) * StoredElementBytes(spec); }

float HalfToFloat(std::uint16_t half) {
  const std::uint32_t sign = (half >> 15) & 1u;
  const std::uint32_t exponent = (half >> 10) & 0x1fu;
  const std::uint32_t mantissa = half & 0x3ffu;
  float magnitude;
  if (exponent == 0) magnitude = std::ldexp(static_cast<float>(mantissa), -24);  // zero and subnormals
  else if (exponent == 31) magnitude = mantissa ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  else magnitude = std::ldexp(static_cast<float>(mantissa | 0x400u), static_cast<int>(exponent) - 25);
  return sign ? -magnitude : magnitude;
}

Tensor DecodeWeight(const WeightSpec& spec, const std::uint8_t* bytes) {
  const std::int64_t n = ElementCount(spec.shape);
  Tensor t;
  t.dtype = spec.dtype;
  t.shape = spec.shape;
  const bool is_float = spec.dtype == DataType::kFloat32;
  if (is_float) t.floats.resize(n);
  else t.ints.resize(n);
  for (std::int64_t i = 0; i < n; ++i) {
    if (!spec.quantization) {
      if (spec.dtype == DataType::kFloat32) t.floats[i] = ReadLittleEndian<float>(bytes + 4 * i);
      else if (spec.dtype == DataType::kInt32) t.ints[i] = ReadLittleEndian<std::int32_t>(bytes + 4 * i);
      else t.ints[i] = bytes[i] != 0;
      continue;
    }
    const WeightQuantization& q = *spec.quantization;
    if (q.dtype == "float16") {
      t.floats[i] = HalfToFloat(ReadLittleEndian<std::uint16_t>(bytes + 2 * i));
      continue;
    }
    const double stored = q.dtype == "uint8" ? bytes[i] : ReadLittleEndian<std::uint16_t>(bytes + 2 * i);
    // TF.js computes q * scale + min in double precision, then stores float32 or rounds.
    const double value = stored * q.scale + q.min;
    if (is_float) t.floats[i] = static_cast<float>(value);
    else t.ints[i] = static_cast<std::int64_t>(std::llround(value));
  }
  return t;
}

std::map<std::string, Tensor> DecodeWeights(const std::vector<WeightSpec>& specs, const std::vector<std::uint8_t>& data,
                                            const std::string& data_name) {
  std::int64_t needed = 0;
  for (const WeightSpec& s : specs) needed += WeightByteSize(s);
  const auto have = static_cast<std::int64_t>(data.size());
  std::map<std::string, Tensor> weights;
  std::int64_t offset = 0;
  for (const WeightSpec& s : specs) {
    const std::int64_t size = WeightByteSize(s);
    if (offset + size > have)
      throw IoError(data_name + ": holds " + std::to_string(have) + " bytes, the weightsManifest needs " +
                    std::to_string(needed) + " (weight \"" + s.name + "\" at byte " + std::to_string(offset) +
                    " does not fit); the file is truncated or belongs to another model: fetch it again "
                    "(scripts/fetch_models.sh)");
    weights[s.name] = DecodeWeight(s, data.data() + offset);
    offset += size;
  }
  if (offset != have)
    throw IoError(data_name + ": holds " + std::to_string(have) + " bytes, the weightsManifest needs " +
                  std::to_string(needed) + "; the file belongs to another model version: fetch it again "
                  "(scripts/fetch_models.sh)");
  return weights;
}

}  // namespace tcap::dnn
