// TF.js -> ONNX on hand-made graphs whose outputs are computed independently (NHWC
// reference loops with TF's SAME padding), run through OpenCV DNN as the product does.

#include "tools/model_import/tfjs_to_onnx.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/dnn.hpp>

#include <algorithm>

#include "common/io/io_error.h"
#include "tests/support/error_message.h"
#include "tests/tools/model_import/tiny_tfjs_model.h"

namespace tcap::dnn {
namespace {

using ::testing::HasSubstr;
using testing_dnn::AttrInt;
using testing_dnn::AttrInts;
using testing_dnn::AttrString;
using testing_dnn::AttrStrings;
using testing_dnn::ScratchDir;
using testing_dnn::TinyModel;

/// Deterministic values with both signs: v(i) = ((i * a) mod m - m / 2) / d.
std::vector<float> Pattern(size_t n, int a, int m, float d) {
  std::vector<float> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<float>(static_cast<int>((i * a) % m) - m / 2) / d;
  return v;
}

/// Runs a converted graph in OpenCV DNN (CPU) on an NHWC input; returns the outputs flat.
std::vector<std::vector<float>> RunOpenCv(const ConversionResult& r, const std::vector<float>& nhwc) {
  cv::dnn::Net net = cv::dnn::readNetFromONNX(std::vector<uchar>(r.onnx_bytes.begin(), r.onnx_bytes.end()));
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  const int c = static_cast<int>(r.input_shape[1]), h = static_cast<int>(r.input_shape[2]), w = static_cast<int>(r.input_shape[3]);
  const int dims[] = {1, c, h, w};
  cv::Mat blob(4, dims, CV_32F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) blob.ptr<float>()[(k * h + y) * w + x] = nhwc[(y * w + x) * c + k];
  net.setInput(blob, "input");
  std::vector<cv::String> names;
  for (const auto& o : r.outputs) names.push_back(o.first);
  std::vector<cv::Mat> outs;
  net.forward(outs, names);
  std::vector<std::vector<float>> flat;
  for (const cv::Mat& m : outs) flat.emplace_back(m.ptr<float>(), m.ptr<float>() + m.total());
  return flat;
}

void ExpectNear(const std::vector<float>& got, const std::vector<float>& want, float tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "element " << i;
}

ConversionOptions Options(int h, int w, std::vector<CutTensor> outputs) {
  ConversionOptions o;
  o.input_height = h;
  o.input_width = w;
  o.outputs = std::move(outputs);
  return o;
}

TEST(ConvertToOnnx, FusedConvBiasRelu6WithAsymmetricSamePadding) {
  constexpr int kH = 5, kW = 6, kC = 2, kO = 3;
  TinyModel m;
  m.Input("image", kC);
  const std::vector<float> filter = Pattern(3 * 3 * kC * kO, 13, 17, 2.0f);
  const std::vector<float> bias = {0.5f, -1.0f, 2.0f};
  m.Const("w", {3, 3, kC, kO}, filter);
  m.Const("b", {kO}, bias);
  m.Node("conv", "_FusedConv2D", {"image", "w", "b"},
         {{"strides", AttrInts({1, 2, 2, 1})}, {"padding", AttrString("SAME")},
          {"dilations", AttrInts({1, 1, 1, 1})}, {"data_format", AttrString("NHWC")},
          {"fused_ops", AttrStrings({"BiasAdd", "Relu6"})}, {"num_args", AttrInt(1)}});
  ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(m.Write(dir, "conv"));
  const ConversionResult r = ConvertToOnnx(model, Options(kH, kW, {{"conv", "out"}}));
  EXPECT_EQ(r.input_shape, (std::vector<std::int64_t>{1, kC, kH, kW}));
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_EQ(r.outputs[0].second, (std::vector<std::int64_t>{1, 3, 3, kO}));  // NHWC

  const std::vector<float> x = Pattern(kH * kW * kC, 37, 23, 3.0f);
  int oh, ow;
  std::vector<float> want = testing_dnn::ReferenceConv(x, kH, kW, kC, filter, 3, 3, kO, 2, false, &oh, &ow);
  for (size_t i = 0; i < want.size(); ++i) want[i] = std::clamp(want[i] + bias[i % kO], 0.0f, 6.0f);
  // The case must exercise both ends of ReLU6 and the padded border.
  EXPECT_GT(std::count(want.begin(), want.end(), 0.0f), 0);
  EXPECT_GT(std::count(want.begin(), want.end(), 6.0f), 0);
  ExpectNear(RunOpenCv(r, x)[0], want, 1e-4f);
}

TEST(ConvertToOnnx, DepthwiseMultiplierWithBiasAndPrelu) {
  constexpr int kH = 4, kW = 4, kC = 2, kM = 2;
  TinyModel m;
  m.Input("image", kC);
  const std::vector<float> filter = Pattern(3 * 3 * kC * kM, 7, 9, 8.0f);  // multiples of 1/8: exact in fp16
  const std::vector<float> bias = {0.25f, -0.5f, 0.0f, 1.0f};
  const std::vector<float> alpha = {0.1f, 0.2f, 0.3f, 0.4f};
  m.Const("w", {3, 3, kC, kM}, filter, "float16");
  m.Const("b", {kC * kM}, bias);
  m.Const("alpha", {1, 1, kC * kM}, alpha);
  m.Node("dw", "FusedDepthwiseConv2dNative", {"image", "w", "b", "alpha"},
         {{"strides", AttrInts({1, 1, 1, 1})}, {"padding", AttrString("SAME")},
          {"fused_ops", AttrStrings({"BiasAdd", "Prelu"})}, {"num_args", AttrInt(2)}});
  ScratchDir dir;
  const ConversionResult r = ConvertToOnnx(TfjsGraphModel::Load(m.Write(dir, "dw")), Options(kH, kW, {{"dw", "out"}}));
  const std::vector<float> x = Pattern(kH * kW * kC, 5, 11, 2.0f);
  int oh, ow;
  std::vector<float> want = testing_dnn::ReferenceConv(x, kH, kW, kC, filter, 3, 3, kC * kM, 1, true, &oh, &ow);
  for (size_t i = 0; i < want.size(); ++i) {
    const float v = want[i] + bias[i % (kC * kM)];
    want[i] = v < 0 ? v * alpha[i % (kC * kM)] : v;
  }
  ExpectNear(RunOpenCv(r, x)[0], want, 1e-4f);
}

TEST(ConvertToOnnx, MeanMatMulAndReshapeKeepTfElementOrder) {
  constexpr int kH = 2, kW = 3, kC = 4, kN = 3;
  TinyModel m;
  m.Input("image", kC);
  m.IntConst("axes", {2}, {1, 2});
  m.Node("mean", "Mean", {"image", "axes"}, {{"keep_dims", testing_dnn::AttrBool(false)}});
  const std::vector<float> kernel = Pattern(kC * kN, 3, 7, 4.0f);  // [K, N]: Gemm needs W^T
  const std::vector<float> bias = {1.0f, -2.0f, 0.5f};
  m.Const("kernel", {kC, kN}, kernel);
  m.Const("bias", {kN}, bias);
  m.Node("fc", "_FusedMatMul", {"mean", "kernel", "bias"},
         {{"fused_ops", AttrStrings({"BiasAdd"})}, {"transpose_a", testing_dnn::AttrBool(false)},
          {"transpose_b", testing_dnn::AttrBool(false)}, {"num_args", AttrInt(1)}});
  m.IntConst("shape", {3}, {1, -1, 2});
  m.Node("flat", "Reshape", {"image", "shape"});
  ScratchDir dir;
  const ConversionResult r =
      ConvertToOnnx(TfjsGraphModel::Load(m.Write(dir, "fc")), Options(kH, kW, {{"fc", "fc"}, {"flat", "flat"}}));
  EXPECT_EQ(r.outputs[0].second, (std::vector<std::int64_t>{1, kN}));
  EXPECT_EQ(r.outputs[1].second, (std::vector<std::int64_t>{1, kH * kW * kC / 2, 2}));
  const std::vector<float> x = Pattern(kH * kW * kC, 11, 13, 3.0f);
  std::vector<float> want_fc(kN);
  for (int n = 0; n < kN; ++n) {
    double acc = bias[n];
    for (int k = 0; k < kC; ++k) {
      double mean = 0;
      for (int p = 0; p < kH * kW; ++p) mean += x[p * kC + k];
      acc += mean / (kH * kW) * kernel[k * kN + n];
    }
    want_fc[n] = static_cast<float>(acc);
  }
  const auto out = RunOpenCv(r, x);
  ExpectNear(out[0], want_fc, 1e-5f);
  ExpectNear(out[1], x, 0.0f);  // TF's reshape keeps NHWC element order
}

TEST(ConvertToOnnx, IntImageInputCastAndReshapeChainsFoldAway) {
  TinyModel m;
  m.Input("image", 3, "DT_INT32");
  m.Node("cast", "Cast", {"image"}, {{"SrcT", {{"type", "DT_INT32"}}}, {"DstT", {{"type", "DT_FLOAT"}}}});
  m.IntConst("zero", {}, {0});
  m.Node("expand", "ExpandDims", {"cast", "zero"});
  m.Node("squeeze", "Squeeze", {"expand"}, {{"squeeze_dims", AttrInts({0})}});
  m.Const("mean", {1, 1, 1, 3}, {100.0f, 50.0f, 0.0f});
  m.Node("sub", "Sub", {"squeeze", "mean"});
  m.Const("scale", {}, {0.5f});
  m.Node("mul", "Mul", {"scale", "sub"});
  ScratchDir dir;
  const ConversionResult r = ConvertToOnnx(TfjsGraphModel::Load(m.Write(dir, "int")), Options(2, 2, {{"mul", "out"}}));
  EXPECT_EQ(r.onnx_nodes, 3);  // Sub, Mul and the output Transpose: no Cast, no reshapes
  const std::vector<float> x = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110};
  std::vector<float> want(x.size());
  const float mean[] = {100, 50, 0};
  for (size_t i = 0; i < x.size(); ++i) want[i] = (x[i] - mean[i % 3]) * 0.5f;
  ExpectNear(RunOpenCv(r, x)[0], want, 0.0f);
}

TEST(ConvertToOnnx, CutLeavesUnsupportedPostProcessingBehind) {
  TinyModel m;
  m.Input("image", 1);
  m.Node("relu", "Relu", {"image"});
  m.IntConst("k", {}, {2});
  m.Node("topk", "TopKV2", {"relu", "k"});
  ScratchDir dir;
  const TfjsGraphModel model = TfjsGraphModel::Load(m.Write(dir, "cut"));
  const ConversionResult r = ConvertToOnnx(model, Options(2, 2, {{"relu", "out"}}));
  EXPECT_EQ(r.tf_nodes, 2);  // image, relu
  EXPECT_EQ(r.tf_ops.count("TopKV2"), 0u);
  const std::string msg = testing::ErrorMessage<IoError>([&] { ConvertToOnnx(model, Options(2, 2, {{"topk", "out"}})); });
  EXPECT_THAT(msg, HasSubstr("node \"topk\" (TopKV2): op not supported by the importer; cut the graph before it"));
  EXPECT_THAT(testing::ErrorMessage<IoError>([&] { ConvertToOnnx(model, Options(2, 2, {{"nothere", "out"}})); }),
              HasSubstr("no tensor \"nothere\" in the model"));
}

TEST(ConversionOptions, ValidateNamesTheField) {
  ConversionOptions o = Options(0, 4, {{"a", "b"}});
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }), HasSubstr("input_height"));
  o = Options(4, 4, {});
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }), HasSubstr("outputs"));
  o = Options(4, 4, {{"a", "x"}, {"b", "x"}});
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }), HasSubstr("\"x\" is used twice"));
}

}  // namespace
}  // namespace tcap::dnn
