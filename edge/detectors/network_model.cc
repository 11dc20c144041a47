#include "edge/detectors/network_model.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace tcap {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + "; " + kModelFix);
}

}  // namespace

NetworkSpec NetworkSpec::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "missing model sidecar");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    Fail(path, std::string("invalid JSON (") + e.what() + ")");
  }
  NetworkSpec s;
  try {
    s.name = j.value("name", fs::path(path).stem().string());
    const nlohmann::json& input = j.at("input");
    s.input_name = input.at("name").get<std::string>();
    const std::vector<int> shape = input.at("shape").get<std::vector<int>>();
    if (shape.size() != 4 || shape[1] != 3 || input.value("layout", "NCHW") != "NCHW") {
      Fail(path, "the input must be NCHW with 3 channels, the sidecar says " + input.at("shape").dump());
    }
    s.input_height = shape[2];
    s.input_width = shape[3];
    s.pixel_scale = input.at("pixel_scale").get<double>();
    s.pixel_offset = input.at("pixel_offset").get<double>();
    for (const nlohmann::json& o : j.at("outputs")) {
      s.output_names.push_back(o.at("name").get<std::string>());
      s.output_shapes.push_back(o.at("shape").get<std::vector<int>>());
    }
  } catch (const nlohmann::json::exception& e) {
    Fail(path, std::string("sidecar field missing or of the wrong type (") + e.what() + ")");
  }
  if (s.input_width <= 0 || s.input_height <= 0) Fail(path, "input width and height must be > 0");
  if (!(s.pixel_scale > 0)) Fail(path, "input pixel_scale must be > 0");
  if (s.output_names.empty()) Fail(path, "no outputs");
  return s;
}

NetworkModel::NetworkModel(const std::string& dir, const std::string& name) {
  if (!fs::is_directory(dir)) Fail(dir, "model folder not found");
  spec_ = NetworkSpec::Read((fs::path(dir) / (name + ".json")).string());
  onnx_path_ = (fs::path(dir) / (name + ".onnx")).string();
  if (!fs::is_regular_file(onnx_path_)) Fail(onnx_path_, "missing ONNX model");
  try {
    net_ = cv::dnn::readNetFromONNX(onnx_path_);
  } catch (const cv::Exception& e) {
    Fail(onnx_path_,
         std::string("OpenCV cannot read this ONNX file, it is corrupt or from another importer (") + e.what() + ")");
  }
  if (net_.empty()) Fail(onnx_path_, "OpenCV read an empty network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

std::map<std::string, cv::Mat> NetworkModel::Run(const std::vector<cv::Mat>& crops) {
  if (crops.empty()) throw std::invalid_argument("NetworkModel::Run(" + spec_.name + "): empty batch");
  for (const cv::Mat& c : crops) {
    if (c.cols != spec_.input_width || c.rows != spec_.input_height || c.type() != CV_8UC3) {
      throw std::invalid_argument("NetworkModel::Run(" + spec_.name + "): crops must be 8-bit BGR " +
                                  std::to_string(spec_.input_width) + " x " + std::to_string(spec_.input_height) +
                                  ", got " + std::to_string(c.cols) + " x " + std::to_string(c.rows) + " type " +
                                  std::to_string(c.type()));
    }
  }
  // blobFromImage computes (pixel - mean) * scale; the networks take RGB: swap from OpenCV's BGR.
  const double mean = -spec_.pixel_offset / spec_.pixel_scale;
  // The imported graphs fix the batch at 1 (their Reshape constants), so a batch runs one
  // crop per forward pass and the outputs are stacked.
  std::map<std::string, cv::Mat> named;
  for (size_t n = 0; n < crops.size(); ++n) {
    net_.setInput(
        cv::dnn::blobFromImage(crops[n], spec_.pixel_scale, cv::Size(), cv::Scalar::all(mean), true, false, CV_32F),
        spec_.input_name);
    std::vector<cv::Mat> outs;
    net_.forward(outs, spec_.output_names);
    for (size_t i = 0; i < outs.size(); ++i) {
      cv::Mat& stacked = named[spec_.output_names[i]];
      if (n == 0) {
        std::vector<int> sizes(outs[i].size.p, outs[i].size.p + outs[i].dims);
        sizes[0] = static_cast<int>(crops.size());
        stacked.create(static_cast<int>(sizes.size()), sizes.data(), CV_32F);
      }
      const size_t per = outs[i].total();
      std::copy(outs[i].ptr<float>(), outs[i].ptr<float>() + per, stacked.ptr<float>() + n * per);
    }
  }
  return named;
}

std::vector<float> BatchRow(const cv::Mat& output, int n) {
  const size_t per = output.total() / static_cast<size_t>(output.size[0]);
  const float* begin = output.ptr<float>() + per * n;
  return std::vector<float>(begin, begin + per);
}

}  // namespace tcap
