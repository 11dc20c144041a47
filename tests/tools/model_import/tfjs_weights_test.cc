// TF.js weight decoding: IEEE half values, the uint8/uint16 affine forms (q * scale + min),
// raw float32/int32, and shards whose size disagrees with the manifest.

#include "tools/model_import/tfjs_weights.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/io/io_error.h"
#include "tests/support/error_message.h"

namespace tcap::dnn {
namespace {

using ::testing::HasSubstr;

TEST(HalfToFloat, DecodesNormalSubnormalAndSpecialValues) {
  EXPECT_EQ(HalfToFloat(0x3c00), 1.0f);
  EXPECT_EQ(HalfToFloat(0xc000), -2.0f);
  EXPECT_EQ(HalfToFloat(0x7bff), 65504.0f);             // largest half
  EXPECT_EQ(HalfToFloat(0x3555), 0.333251953125f);      // 1/3 rounded to half
  EXPECT_EQ(HalfToFloat(0x0001), std::ldexp(1.0f, -24)); // smallest subnormal
  EXPECT_EQ(HalfToFloat(0x0400), std::ldexp(1.0f, -14)); // smallest normal
  EXPECT_EQ(HalfToFloat(0x0000), 0.0f);
  EXPECT_TRUE(std::signbit(HalfToFloat(0x8000)));
  EXPECT_EQ(HalfToFloat(0x7c00), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(HalfToFloat(0x7e00)));
}

WeightSpec Spec(const std::string& json) { return ParseWeightSpec(nlohmann::json::parse(json), "m.json"); }

TEST(DecodeWeight, Float16Quantization) {
  const WeightSpec s = Spec(R"({"name":"w","shape":[3],"dtype":"float32","quantization":{"dtype":"float16"}})");
  EXPECT_EQ(WeightByteSize(s), 6);
  const std::uint8_t bytes[] = {0x00, 0x3c, 0x00, 0xc0, 0x00, 0x38};  // 1, -2, 0.5 little-endian
  EXPECT_EQ(DecodeWeight(s, bytes).floats, (std::vector<float>{1.0f, -2.0f, 0.5f}));
}

TEST(DecodeWeight, Uint8AffineIsQTimesScalePlusMin) {
  const WeightSpec s =
      Spec(R"({"name":"w","shape":[1,3],"dtype":"float32","quantization":{"dtype":"uint8","scale":0.5,"min":-1}})");
  EXPECT_EQ(WeightByteSize(s), 3);
  const std::uint8_t bytes[] = {0, 1, 255};
  const Tensor t = DecodeWeight(s, bytes);
  EXPECT_EQ(t.shape, (std::vector<std::int64_t>{1, 3}));
  EXPECT_EQ(t.floats, (std::vector<float>{-1.0f, -0.5f, 126.5f}));
}

TEST(DecodeWeight, Uint16AffineAndInt32Rounding) {
  const WeightSpec f =
      Spec(R"({"name":"w","shape":[2],"dtype":"float32","quantization":{"dtype":"uint16","scale":0.01,"min":2}})");
  const std::uint8_t bytes[] = {0x00, 0x01, 0xff, 0xff};  // 256, 65535
  EXPECT_EQ(DecodeWeight(f, bytes).floats, (std::vector<float>{static_cast<float>(256 * 0.01 + 2), static_cast<float>(65535 * 0.01 + 2)}));
  const WeightSpec i =
      Spec(R"({"name":"w","shape":[2],"dtype":"int32","quantization":{"dtype":"uint8","scale":0.4,"min":-3}})");
  const std::uint8_t qi[] = {3, 10};  // -1.8 -> -2, 1.0 -> 1
  EXPECT_EQ(DecodeWeight(i, qi).ints, (std::vector<std::int64_t>{-2, 1}));
}

TEST(DecodeWeight, RawFloat32AndInt32) {
  const float f[] = {1.5f, -0.25f};
  EXPECT_EQ(DecodeWeight(Spec(R"({"name":"a","shape":[2],"dtype":"float32"})"), reinterpret_cast<const std::uint8_t*>(f)).floats,
            (std::vector<float>{1.5f, -0.25f}));
  const std::int32_t i[] = {-7, 1 << 30};
  EXPECT_EQ(DecodeWeight(Spec(R"({"name":"b","shape":[2],"dtype":"int32"})"), reinterpret_cast<const std::uint8_t*>(i)).ints,
            (std::vector<std::int64_t>{-7, 1 << 30}));
}

TEST(ParseWeightSpec, RejectsUnsupportedForms) {
  EXPECT_THAT(testing::ErrorMessage<IoError>([] { Spec(R"({"name":"s","shape":[1],"dtype":"string"})"); }),
              HasSubstr("m.json: weight \"s\": unsupported dtype \"string\""));
  EXPECT_THAT(testing::ErrorMessage<IoError>(
                  [] { Spec(R"({"name":"q","shape":[1],"dtype":"float32","quantization":{"dtype":"int4"}})"); }),
              HasSubstr("unsupported quantization dtype \"int4\""));
  EXPECT_THAT(testing::ErrorMessage<IoError>(
                  [] { Spec(R"({"name":"q","shape":[1],"dtype":"float32","quantization":{"dtype":"uint8"}})"); }),
              HasSubstr("needs numeric \"scale\" and \"min\""));
}

TEST(DecodeWeights, LaysWeightsEndToEndAndNamesTheShardWhenSizesDisagree) {
  const std::vector<WeightSpec> specs = {Spec(R"({"name":"a","shape":[2],"dtype":"float32"})"),
                                         Spec(R"({"name":"b","shape":[],"dtype":"int32"})")};
  std::vector<std::uint8_t> data(12, 0);
  data[8] = 5;
  const auto w = DecodeWeights(specs, data, "x.bin");
  EXPECT_EQ(w.at("b").ints, (std::vector<std::int64_t>{5}));
  data.pop_back();
  const std::string short_msg = testing::ErrorMessage<IoError>([&] { DecodeWeights(specs, data, "x.bin"); });
  EXPECT_THAT(short_msg, HasSubstr("x.bin: holds 11 bytes, the weightsManifest needs 12 (weight \"b\""));
  EXPECT_THAT(short_msg, HasSubstr("scripts/fetch_models.sh"));
  data.resize(13);
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { DecodeWeights(specs, data, "x.bin"); }),
              HasSubstr("x.bin: holds 13 bytes, the weightsManifest needs 12"));
}

}  // namespace
}  // namespace tcap::dnn
