#pragma once
/// @file Writes small hand-made TF.js graph models (model.json + one .bin shard) for the
/// importer tests, and reference implementations of the TF ops they use (NHWC, TF's SAME
/// padding), so that expected outputs are computed independently of the converter.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tools/model_import/tensor.h"
#include "tests/support/io_test_util.h"

namespace tcap::testing_dnn {

using testing_io::ScratchDir;

inline std::string Base64(const std::string& s) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  int bits = 0, buffer = 0;
  for (unsigned char c : s) {
    buffer = (buffer << 8) | c, bits += 8;
    while (bits >= 6) out.push_back(kAlphabet[(buffer >> (bits -= 6)) & 63]);
  }
  if (bits > 0) out.push_back(kAlphabet[(buffer << (6 - bits)) & 63]);
  while (out.size() % 4) out.push_back('=');
  return out;
}

/// AttrValue JSON forms as tensorflowjs_converter writes them.
inline nlohmann::json AttrInts(const std::vector<int>& v) {
  nlohmann::json list = nlohmann::json::array();
  for (int i : v) list.push_back(std::to_string(i));
  return {{"list", {{"i", list}}}};
}
inline nlohmann::json AttrString(const std::string& s) { return {{"s", Base64(s)}}; }
inline nlohmann::json AttrStrings(const std::vector<std::string>& v) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : v) list.push_back(Base64(s));
  return {{"list", {{"s", list}}}};
}
inline nlohmann::json AttrInt(int i) { return {{"i", std::to_string(i)}}; }
inline nlohmann::json AttrBool(bool b) { return {{"b", b}}; }

/// A TF.js graph model under construction.
class TinyModel {
 public:
  /// The image input: Placeholder `name` of shape [1, -1, -1, channels].
  void Input(const std::string& name, int channels, const std::string& dtype = "DT_FLOAT") {
    nlohmann::json dims = {{{"size", "1"}}, {{"size", "-1"}}, {{"size", "-1"}}, {{"size", std::to_string(channels)}}};
    nodes_.push_back({{"name", name}, {"op", "Placeholder"},
                      {"attr", {{"dtype", {{"type", dtype}}}, {"shape", {{"shape", {{"dim", dims}}}}}}}});
  }
  /// A float32 Const stored as `stored`: "float32", "float16" or "uint8" (affine, scale/min).
  void Const(const std::string& name, const std::vector<std::int64_t>& shape, const std::vector<float>& values,
             const std::string& stored = "float32", double scale = 1, double min = 0) {
    nlohmann::json w = {{"name", name}, {"shape", shape}, {"dtype", "float32"}};
    if (stored == "float32") {
      Append(values.data(), values.size() * 4);
    } else if (stored == "float16") {
      w["quantization"] = {{"dtype", "float16"}, {"original_dtype", "float32"}};
      for (float v : values) {
        const std::uint16_t h = FloatToHalf(v);
        Append(&h, 2);
      }
    } else {
      w["quantization"] = {{"dtype", "uint8"}, {"scale", scale}, {"min", min}, {"original_dtype", "float32"}};
      for (float v : values) {
        const auto q = static_cast<std::uint8_t>(std::lround((v - min) / scale));
        Append(&q, 1);
      }
    }
    Declare(name, w, "DT_FLOAT");
  }
  void IntConst(const std::string& name, const std::vector<std::int64_t>& shape, const std::vector<std::int32_t>& values) {
    Append(values.data(), values.size() * 4);
    Declare(name, {{"name", name}, {"shape", shape}, {"dtype", "int32"}}, "DT_INT32");
  }
  void Node(const std::string& name, const std::string& op, const std::vector<std::string>& inputs,
            nlohmann::json attr = nlohmann::json::object()) {
    attr["T"] = {{"type", "DT_FLOAT"}};
    nodes_.push_back({{"name", name}, {"op", op}, {"input", inputs}, {"attr", attr}});
  }
  /// Writes <dir>/<stem>.json and <stem>.bin; returns the model.json path. `bin_bytes_dropped`
  /// cuts the shard short (a corrupt download).
  std::string Write(const ScratchDir& dir, const std::string& stem, size_t bin_bytes_dropped = 0) const {
    nlohmann::json doc = {{"format", "graph-model"},
                          {"generatedBy", "tcap test"},
                          {"modelTopology", {{"node", nodes_}}},
                          {"weightsManifest", {{{"paths", {stem + ".bin"}}, {"weights", weights_}}}}};
    dir.Write(stem + ".bin", bin_.substr(0, bin_.size() - bin_bytes_dropped));
    return dir.Write(stem + ".json", doc.dump());
  }

  /// IEEE half of `v` (round to nearest even; normal range only, which the tests use).
  static std::uint16_t FloatToHalf(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    const std::uint32_t sign = (bits >> 16) & 0x8000u;
    const int exponent = static_cast<int>((bits >> 23) & 0xff) - 127 + 15;
    std::uint32_t mantissa = bits & 0x7fffffu;
    if (v == 0) return static_cast<std::uint16_t>(sign);
    std::uint32_t half = sign | (static_cast<std::uint32_t>(exponent) << 10) | (mantissa >> 13);
    const std::uint32_t rest = mantissa & 0x1fffu;
    if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;
    return static_cast<std::uint16_t>(half);
  }

 private:
  void Append(const void* p, size_t n) { bin_.append(static_cast<const char*>(p), n); }
  void Declare(const std::string& name, const nlohmann::json& w, const std::string& dtype) {
    weights_.push_back(w);
    nodes_.push_back({{"name", name}, {"op", "Const"}, {"attr", {{"dtype", {{"type", dtype}}}}}});
  }
  nlohmann::json nodes_ = nlohmann::json::array();
  nlohmann::json weights_ = nlohmann::json::array();
  std::string bin_;
};

/// TF Conv2D (NHWC input, HWIO filter) with SAME padding: the reference the converted graph
/// must match. `depthwise`: filter [kh, kw, C, M], output channel c * M + m.
inline std::vector<float> ReferenceConv(const std::vector<float>& x, int h, int w, int c, const std::vector<float>& f,
                                        int kh, int kw, int co, int stride, bool depthwise, int* oh, int* ow) {
  *oh = (h + stride - 1) / stride, *ow = (w + stride - 1) / stride;
  // TF: the total padding is split with the smaller half before (written out here, not
  // taken from the code under test).
  const int pad_top = std::max((*oh - 1) * stride + kh - h, 0) / 2, pad_left = std::max((*ow - 1) * stride + kw - w, 0) / 2;
  const int m = depthwise ? co / c : 0;
  std::vector<float> out(static_cast<size_t>(*oh) * *ow * co, 0.0f);
  for (int y = 0; y < *oh; ++y)
    for (int xo = 0; xo < *ow; ++xo)
      for (int o = 0; o < co; ++o) {
        double acc = 0;
        for (int ky = 0; ky < kh; ++ky)
          for (int kx = 0; kx < kw; ++kx) {
            const int iy = y * stride + ky - pad_top, ix = xo * stride + kx - pad_left;
            if (iy < 0 || iy >= h || ix < 0 || ix >= w) continue;
            if (depthwise) {
              const int ci = o / m, mi = o % m;
              acc += x[(iy * w + ix) * c + ci] * f[((ky * kw + kx) * c + ci) * m + mi];
            } else {
              for (int ci = 0; ci < c; ++ci) acc += x[(iy * w + ix) * c + ci] * f[((ky * kw + kx) * c + ci) * co + o];
            }
          }
        out[(y * *ow + xo) * co + o] = static_cast<float>(acc);
      }
  return out;
}

}  // namespace tcap::testing_dnn
