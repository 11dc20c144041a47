#include "edge/detectors/network_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace tcap {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the test's temp dir.
fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("tcap_network_model_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

const char* kSidecar = R"({"name": "tiny", "input": {"name": "input", "shape": [1, 3, 8, 8], "layout": "NCHW",
  "pixel_scale": 0.00392156862745098, "pixel_offset": 0.0}, "outputs": [{"name": "out", "shape": [1, 4]}]})";

// The message of the std::runtime_error `f` throws.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(NetworkModel, MissingFolderNamesItAndTheFix) {
  const std::string message = ErrorOf([] { NetworkModel("/nonexistent/models", "handdetect"); });
  EXPECT_NE(message.find("/nonexistent/models"), std::string::npos) << message;
  EXPECT_NE(message.find("scripts/fetch_models.sh"), std::string::npos) << message;
  EXPECT_NE(message.find("tcap models import"), std::string::npos) << message;
}

TEST(NetworkModel, MissingOrCorruptFilesAreNamed) {
  const fs::path dir = TempDir("files");
  std::string message = ErrorOf([&] { NetworkModel(dir.string(), "tiny"); });
  EXPECT_NE(message.find("tiny.json"), std::string::npos) << message;  // no sidecar
  Write(dir / "tiny.json", kSidecar);
  message = ErrorOf([&] { NetworkModel(dir.string(), "tiny"); });
  EXPECT_NE(message.find("tiny.onnx"), std::string::npos) << message;  // no model
  Write(dir / "tiny.onnx", "this is not a protobuf");
  message = ErrorOf([&] { NetworkModel(dir.string(), "tiny"); });
  EXPECT_NE(message.find("tiny.onnx"), std::string::npos) << message;  // corrupt model
  EXPECT_NE(message.find("tcap models import"), std::string::npos) << message;
}

TEST(NetworkSpec, ReadsTheImportersSidecarAndNamesBadFields) {
  const fs::path dir = TempDir("spec");
  Write(dir / "tiny.json", kSidecar);
  const NetworkSpec spec = NetworkSpec::Read((dir / "tiny.json").string());
  EXPECT_EQ(spec.input_name, "input");
  EXPECT_EQ(spec.input_width, 8);
  EXPECT_EQ(spec.input_height, 8);
  EXPECT_NEAR(spec.pixel_scale, 1.0 / 255, 1e-12);
  ASSERT_EQ(spec.output_names.size(), 1u);
  EXPECT_EQ(spec.output_names[0], "out");
  Write(dir / "bad.json", R"({"input": {"name": "input"}, "outputs": []})");
  const std::string message = ErrorOf([&] { NetworkSpec::Read((dir / "bad.json").string()); });
  EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
  Write(dir / "broken.json", "{");
  EXPECT_NE(ErrorOf([&] { NetworkSpec::Read((dir / "broken.json").string()); }).find("invalid JSON"),
            std::string::npos);
}

}  // namespace
}  // namespace tcap
