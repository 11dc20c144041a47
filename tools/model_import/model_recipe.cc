#include "tools/model_import/model_recipe.h"

#include <set>
#include <stdexcept>

#include "common/io/io_error.h"
#include "common/io/json_util.h"

namespace tcap::dnn {

InputRange InputRange::Parse(const std::string& text) {
  if (text == "0..1") return {text, 1.0 / 255.0, 0.0};
  if (text == "0..255") return {text, 1.0, 0.0};
  if (text == "-1..1") return {text, 2.0 / 255.0, -1.0};
  throw std::invalid_argument("input range \"" + text + "\" is not one of 0..1, 0..255, -1..1");
}

void ModelRecipe::Validate() const {
  if (name.empty()) throw std::invalid_argument("recipe.name must not be empty");
  if (name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") != std::string::npos)
    throw std::invalid_argument("recipe.name \"" + name + "\" may hold only letters, digits, '.', '_' and '-'");
  if (package.empty()) throw std::invalid_argument("recipe.package must not be empty");
  if (version.empty()) throw std::invalid_argument("recipe.version must not be empty");
  if (model_json.empty()) throw std::invalid_argument("recipe.model_json must not be empty");
  ConversionOptions options;
  options.input_height = input_height;
  options.input_width = input_width;
  options.outputs = outputs;
  try {
    options.Validate();
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    const std::string prefix = "ConversionOptions.";
    if (what.rfind(prefix, 0) == 0) what = "recipe." + what.substr(prefix.size());
    throw std::invalid_argument(what);
  }
}

std::vector<ModelRecipe> LoadRecipes(const std::string& path) {
  const nlohmann::json doc = detail::LoadJsonFile(path);
  if (!doc.is_object() || !doc.contains("models") || !doc["models"].is_array())
    throw IoError(path + ": expected an object with a \"models\" array");
  std::vector<ModelRecipe> recipes;
  std::set<std::string> names;
  for (size_t i = 0; i < doc["models"].size(); ++i) {
    const nlohmann::json& m = doc["models"][i];
    ModelRecipe r;
    const std::string where = path + ": models[" + std::to_string(i) + "]" +
                              (m.is_object() && m.contains("name") ? " \"" + m["name"].dump() + "\"" : "");
    try {
      r.source = m;
      r.name = m.at("name").get<std::string>();
      r.package = m.at("package").get<std::string>();
      r.version = m.at("version").get<std::string>();
      r.model_json = m.at("model_json").get<std::string>();
      const nlohmann::json& input = m.at("input");
      r.input_height = input.at("height").get<std::int64_t>();
      r.input_width = input.at("width").get<std::int64_t>();
      r.range = InputRange::Parse(input.at("range").get<std::string>());
      for (const auto& o : m.at("outputs")) r.outputs.push_back({o.at("tensor").get<std::string>(), o.at("name").get<std::string>()});
      r.notes = m.value("notes", "");
      r.Validate();
    } catch (const nlohmann::json::exception& e) {
      throw IoError(where + ": " + e.what());
    } catch (const std::invalid_argument& e) {
      throw IoError(where + ": " + e.what());
    }
    if (!names.insert(r.name).second) throw IoError(where + ": a second recipe named \"" + r.name + "\"");
    recipes.push_back(std::move(r));
  }
  return recipes;
}

}  // namespace tcap::dnn
