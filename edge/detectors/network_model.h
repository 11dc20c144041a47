#pragma once
/// @file One imported network on OpenCV DNN (CPU, DNN_BACKEND_OPENCV): `<dir>/<name>.onnx`
/// as `tcap models import` writes it, and its JSON sidecar `<dir>/<name>.json`
/// (tools/model_import/model_import.h), which says how to feed the network (input name, NCHW shape,
/// RGB value = pixel * pixel_scale + pixel_offset) and what it returns (output names and
/// shapes; 4-D outputs are NHWC, as TF.js gives them).

#include <map>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

namespace tcap {

/// What the sidecar says about a network.
struct NetworkSpec {
  std::string name;
  std::string input_name;
  int input_width = 0, input_height = 0;
  /// Input value = pixel * pixel_scale + pixel_offset, pixel in 0..255 RGB.
  double pixel_scale = 1.0, pixel_offset = 0.0;
  std::vector<std::string> output_names;
  std::vector<std::vector<int>> output_shapes;  ///< as the sidecar gives them (batch 1)

  /// Reads a sidecar. @throws std::runtime_error naming the file and the missing or invalid
  /// field, and the fix (re-import).
  static NetworkSpec Read(const std::string& json_path);
};

/// The fix printed with every missing-model error.
inline constexpr const char* kModelFix = "run scripts/fetch_models.sh, then tcap models import (see README)";

/// A loaded network. Not thread safe (cv::dnn::Net is not): one instance per thread.
class NetworkModel {
 public:
  /// Loads `<dir>/<name>.onnx` and `<dir>/<name>.json`.
  /// @throws std::runtime_error naming the folder or file and the fix when the folder or a
  /// file is missing, the sidecar is invalid or OpenCV cannot read the ONNX file.
  NetworkModel(const std::string& dir, const std::string& name);

  const NetworkSpec& spec() const { return spec_; }
  const std::string& onnx_path() const { return onnx_path_; }

  /// Runs `crops` (8-bit BGR, each input_width x input_height) and returns every output by
  /// name, batch first (N x the sidecar's shape without its batch), float, in the network's
  /// NHWC order. One forward pass per crop: the imported graphs have batch 1 built into their
  /// Reshape constants (OpenCV 4.6 rejects a batch of 2 on every hand and palm model).
  /// @throws std::invalid_argument for an empty batch or a crop of the wrong size or type.
  std::map<std::string, cv::Mat> Run(const std::vector<cv::Mat>& crops);

 private:
  NetworkSpec spec_;
  std::string onnx_path_;
  cv::dnn::Net net_;
};

/// The values of row `n` (a batch element) of a network output, flattened.
std::vector<float> BatchRow(const cv::Mat& output, int n);

}  // namespace tcap
