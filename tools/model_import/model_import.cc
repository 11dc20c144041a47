#include "tools/model_import/model_import.h"

#include <chrono>
#include <filesystem>
#include <fstream>

#include "tools/model_import/sha256.h"
#include "tools/model_import/tfjs_graph_model.h"
#include "tools/model_import/tfjs_to_onnx.h"
#include "common/io/io_error.h"
#include "common/io/json_util.h"
#include "common/metrics/stopwatch.h"

namespace tcap::dnn {
namespace fs = std::filesystem;

std::string PackageDir(const ModelRecipe& recipe, const std::string& npm_dir) {
  const fs::path dir = fs::path(npm_dir) / recipe.package;
  const fs::path manifest = dir / "package.json";
  if (!fs::exists(manifest))
    throw IoError(dir.string() + ": npm package " + recipe.package + "@" + recipe.version + " (model \"" + recipe.name +
                  "\") is not there; run scripts/fetch_models.sh");
  const nlohmann::json pkg = detail::LoadJsonFile(manifest.string());
  const std::string version = pkg.value("version", "?");
  if (version != recipe.version)
    throw IoError(manifest.string() + ": version " + version + ", the recipe of \"" + recipe.name + "\" pins " +
                  recipe.version + "; run scripts/fetch_models.sh");
  return dir.string();
}

namespace {

std::string Relative(const fs::path& p, const std::string& npm_dir) { return fs::relative(p, npm_dir).generic_string(); }

void WriteAtomically(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(tmp.string() + ": cannot write (is the model folder writable?)");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw IoError(tmp.string() + ": write failed (disk full?)");
  }
  fs::rename(tmp, path);
}

nlohmann::json Sidecar(const ModelRecipe& recipe, const ConversionResult& result, const TfjsGraphModel& model,
                       const std::string& npm_dir) {
  nlohmann::json j;
  j["name"] = recipe.name;
  j["onnx"] = recipe.name + ".onnx";
  j["opset"] = 11;
  j["converter_version"] = kConverterVersion;
  j["input"] = {{"name", result.input_name},           {"shape", result.input_shape}, {"layout", "NCHW"},
                {"channels", "RGB"},         {"range", recipe.range.text},  {"pixel_scale", recipe.range.scale},
                {"pixel_offset", recipe.range.offset}};
  j["outputs"] = nlohmann::json::array();
  for (size_t i = 0; i < result.outputs.size(); ++i) {
    const auto& [name, shape] = result.outputs[i];
    j["outputs"].push_back({{"name", name},
                            {"tensor", recipe.outputs[i].tensor},
                            {"shape", shape},
                            {"layout", shape.size() == 4 ? "NHWC" : "TF"}});
  }
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& f : model.source_files())
    files.push_back({{"path", Relative(f, npm_dir)}, {"bytes", fs::file_size(f)}, {"sha256", Sha256File(f)}});
  j["source"] = {{"package", recipe.package}, {"version", recipe.version}, {"files", files}};
  j["notes"] = recipe.notes;
  j["recipe"] = recipe.source;
  j["tf_nodes"] = result.tf_nodes;
  j["onnx_nodes"] = result.onnx_nodes;
  return j;
}

}  // namespace

bool IsUpToDate(const ModelRecipe& recipe, const std::string& npm_dir, const std::string& out_dir) {
  const fs::path onnx = fs::path(out_dir) / (recipe.name + ".onnx");
  const fs::path sidecar = fs::path(out_dir) / (recipe.name + ".json");
  if (!fs::exists(onnx) || !fs::exists(sidecar)) return false;
  nlohmann::json j;
  try {
    j = detail::LoadJsonFile(sidecar.string());
  } catch (const IoError&) {
    return false;  // a damaged sidecar is rewritten
  }
  if (j.value("converter_version", 0) != kConverterVersion || j.value("recipe", nlohmann::json()) != recipe.source)
    return false;
  const auto onnx_time = fs::last_write_time(onnx);
  if (!j.contains("source") || !j["source"].contains("files")) return false;
  for (const auto& f : j["source"]["files"]) {
    const fs::path src = fs::path(npm_dir) / f.value("path", "");
    if (!fs::exists(src) || fs::last_write_time(src) > onnx_time) return false;
  }
  return true;
}

ImportReport ImportModel(const ModelRecipe& recipe, const std::string& npm_dir, const std::string& out_dir, bool force) {
  const auto start = std::chrono::steady_clock::now();
  ImportReport report;
  report.name = recipe.name;
  report.onnx_path = (fs::path(out_dir) / (recipe.name + ".onnx")).string();
  const std::string package_dir = PackageDir(recipe, npm_dir);
  if (!force && IsUpToDate(recipe, npm_dir, out_dir)) {
    report.skipped = true;
    return report;
  }
  const std::string model_path = (fs::path(package_dir) / recipe.model_json).string();
  if (!fs::exists(model_path))
    throw IoError(model_path + ": model file of \"" + recipe.name + "\" is not in " + recipe.package + "@" +
                  recipe.version + " (check recipe.model_json; run scripts/fetch_models.sh)");
  const TfjsGraphModel model = TfjsGraphModel::Load(model_path);
  ConversionOptions options;
  options.input_height = recipe.input_height;
  options.input_width = recipe.input_width;
  options.outputs = recipe.outputs;
  const ConversionResult result = ConvertToOnnx(model, options);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw IoError(out_dir + ": cannot create the model folder: " + ec.message());
  WriteAtomically(report.onnx_path, result.onnx_bytes);
  WriteAtomically(fs::path(out_dir) / (recipe.name + ".json"), Sidecar(recipe, result, model, npm_dir).dump(2) + "\n");
  report.tf_nodes = result.tf_nodes;
  report.onnx_nodes = result.onnx_nodes;
  report.milliseconds = MillisecondsSince(start);
  return report;
}

}  // namespace tcap::dnn
