#include "orchestration/models_command.h"

#include <cstdio>
#include <exception>

#include "common/dnn/model_import.h"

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

}  // namespace tcap
