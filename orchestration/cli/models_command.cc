#include "orchestration/cli/models_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <cstdio>
#include <exception>

#include "tools/model_import/model_import.h"

namespace tcap {

int RunModelsImport(const ModelsImportArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const std::vector<dnn::ModelRecipe> recipes = dnn::LoadRecipes(args.recipes);
    bool found = args.only.empty();
    for (const dnn::ModelRecipe& recipe : recipes) {
      if (!args.only.empty() && recipe.name != args.only) continue;
      found = true;
      const dnn::ImportReport r = dnn::ImportModel(recipe, args.npm, args.out, args.force);
      char line[256];
      if (r.skipped) std::snprintf(line, sizeof line, "%-28s up to date", r.name.c_str());
      else
        std::snprintf(line, sizeof line, "%-28s %4d TF ops -> %4d ONNX nodes %8.0f ms", r.name.c_str(), r.tf_nodes,
                      r.onnx_nodes, r.milliseconds);
      out << line << "  " << r.onnx_path << "\n";
    }
    if (!found) {
      err << "tcap models import: no recipe named \"" << args.only << "\" in " << args.recipes << "\n";
      return 2;
    }
    return 0;
  } catch (const std::exception& e) {
    err << "tcap models import: " << e.what() << "\n";
    return 2;
  }
}

void AddModelsCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ModelsImportArgs>();
  CLI::App* models = app.add_subcommand("models", "Detector networks: import the npm TF.js models as ONNX");
  models->require_subcommand(1);
  CLI::App* cmd = models->add_subcommand("import", "Convert the recipes' models into a model folder");
  cmd->add_option("--recipes", args->recipes, "Recipes JSON")->capture_default_str();
  cmd->add_option("--npm", args->npm, "node_modules folder of scripts/fetch_models.sh")->required();
  cmd->add_option("--out", args->out, "Model folder (<name>.onnx + <name>.json)")->required();
  cmd->add_option("--only", args->only, "Import only this recipe");
  cmd->add_flag("--force", args->force, "Convert even when up to date");
  cmd->callback([action, args] { *action = [args] { return RunModelsImport(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap
