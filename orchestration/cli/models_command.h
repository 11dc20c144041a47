#pragma once
/// @file `tcap models import`: converts the npm TF.js detector networks into the local model
/// folder (ONNX + sidecar JSON, tools/model_import/model_import.h).

#include <ostream>
#include <string>
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunModelsImport.
struct ModelsImportArgs {
  std::string recipes = "models/recipes.json";  ///< the recipes (relative to the working directory)
  std::string npm;    ///< node_modules folder of scripts/fetch_models.sh (build/npm/node_modules)
  std::string out;    ///< model folder, e.g. build/models
  std::string only;   ///< import only the recipe of this name (empty: all)
  bool force = false; ///< convert even when up to date
};

/// Imports every recipe (or `only`), printing one line per model: its name, the TF nodes
/// converted, the ONNX nodes written and the milliseconds taken, or "up to date". Returns
/// 0 on success, 2 on bad input (a missing package: "run scripts/fetch_models.sh"; a
/// corrupt model.json or .bin: the message names the file; an unknown --only name).
int RunModelsImport(const ModelsImportArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap models import` (command.h).
void AddModelsCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
