#pragma once
/// @file Decoding of TF.js weight data: the entries of a model.json `weightsManifest` and
/// their bytes in the concatenated .bin shards (TF.js "graph-model" format, weights stored
/// little-endian in manifest order; tfjs-core io/io_utils decodeWeights).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "tools/model_import/tensor.h"

namespace tcap::dnn {

/// The "quantization" object of a weight: the stored form of a float32 or int32 weight.
/// float16: IEEE half values. uint8 / uint16: affine, value = q * scale + min.
struct WeightQuantization {
  std::string dtype;  ///< "float16", "uint8" or "uint16"
  double scale = 1;   ///< affine forms only
  double min = 0;     ///< affine forms only
};

/// One weightsManifest entry.
struct WeightSpec {
  std::string name;
  std::vector<std::int64_t> shape;
  DataType dtype = DataType::kFloat32;  ///< the logical type after decoding
  std::optional<WeightQuantization> quantization;
};

/// Parses a weightsManifest entry. `where` prefixes messages (the model.json path).
/// @throws IoError naming `where` and the weight on a missing field or an unsupported dtype
/// (string weights, unknown quantization).
WeightSpec ParseWeightSpec(const nlohmann::json& entry, const std::string& where);

/// Bytes the weight occupies in the shards (element count x stored element size).
std::int64_t WeightByteSize(const WeightSpec& spec);

/// IEEE 754 binary16 -> binary32, exact (subnormals, infinities and NaN included).
float HalfToFloat(std::uint16_t half);

/// Decodes `spec` from `bytes` (exactly WeightByteSize(spec) of them, little-endian).
Tensor DecodeWeight(const WeightSpec& spec, const std::uint8_t* bytes);

/// Decodes every weight of `specs`, laid end to end in `data` (the shards concatenated).
/// `data_name` names the shard files in messages.
/// @throws IoError "<data_name>: ... <n> bytes, the weightsManifest needs <m> (weight ...)"
/// when the data is shorter or longer than the manifest says, naming the first weight that
/// does not fit.
std::map<std::string, Tensor> DecodeWeights(const std::vector<WeightSpec>& specs, const std::vector<std::uint8_t>& data,
                                            const std::string& data_name);

}  // namespace tcap::dnn
