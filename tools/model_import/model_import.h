#pragma once
/// @file `tcap models import`: recipes + npm files -> <out>/<name>.onnx and <name>.json.
///
/// The sidecar <name>.json describes the network for its users:
///   {"name", "onnx": "<name>.onnx", "opset": 11, "converter_version",
///    "input": {"name", "shape": [1,3,H,W], "layout": "NCHW", "channels": "RGB",
///              "range": "0..1", "pixel_scale", "pixel_offset"},   value = pixel * scale + offset
///    "outputs": [{"name", "tensor", "shape", "layout": "NHWC" | "TF"}],
///    "source": {"package", "version", "files": [{"path", "bytes", "sha256"}]},
///    "notes", "recipe", "tf_nodes", "onnx_nodes"}
/// 4-D outputs are NHWC (TF element order), others in TF order.

#include <string>

#include "tools/model_import/model_recipe.h"

namespace tcap::dnn {

/// Bumped when the converter's output changes, so that `import` redoes existing files.
inline constexpr int kConverterVersion = 1;

/// What importing one model did.
struct ImportReport {
  std::string name;
  bool skipped = false;  ///< up to date: nothing was written
  int tf_nodes = 0;      ///< TF nodes of the cut subgraph
  int onnx_nodes = 0;
  double milliseconds = 0;  ///< read + convert + write
  std::string onnx_path;
};

/// The package folder of `recipe` under `npm_dir` (a node_modules folder), after checking
/// that it holds the pinned version.
/// @throws IoError naming the folder and "run scripts/fetch_models.sh" when it is missing
/// or holds another version.
std::string PackageDir(const ModelRecipe& recipe, const std::string& npm_dir);

/// True when <out>/<name>.onnx and its sidecar exist, the sidecar records this recipe and
/// converter version, and the .onnx is newer than every source file the sidecar lists.
bool IsUpToDate(const ModelRecipe& recipe, const std::string& npm_dir, const std::string& out_dir);

/// Converts one model unless it is up to date (or `force`). Files are written to a
/// temporary name and renamed, the sidecar last, so an interrupted import is redone.
/// @throws IoError naming the file for a missing package, a corrupt model.json or .bin, an
/// unsupported graph, or an unwritable output folder.
ImportReport ImportModel(const ModelRecipe& recipe, const std::string& npm_dir, const std::string& out_dir,
                         bool force = false);

}  // namespace tcap::dnn
