#include "tools/model_import/tfjs_graph_model.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tools/model_import/tfjs_weights.h"
#include "common/io/io_error.h"
#include "common/io/json_util.h"

namespace tcap::dnn {

TensorName TensorName::Parse(const std::string& text) {
  if (text.empty() || text[0] == '^') throw std::invalid_argument("not a data input: \"" + text + "\"");
  TensorName t;
  const size_t colon = text.rfind(':');
  if (colon != std::string::npos && colon + 1 < text.size() &&
      text.find_first_not_of("0123456789", colon + 1) == std::string::npos) {
    t.node = text.substr(0, colon);
    t.index = std::stoi(text.substr(colon + 1));
  } else {
    t.node = text;
  }
  return t;
}

std::string TensorName::Key() const { return index == 0 ? node : node + ":" + std::to_string(index); }

std::string DecodeBase64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  std::string out;
  int bits = 0, buffer = 0;
  for (char c : text) {
    if (c == '=') break;
    const int v = value(c);
    if (v < 0) throw std::invalid_argument("invalid base64 character '" + std::string(1, c) + "'");
    buffer = (buffer << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

std::string TfjsNode::Where() const { return source + ": node \"" + name + "\" (" + op + ")"; }

namespace {

const nlohmann::json* Field(const TfjsNode& n, const std::string& key, const char* kind) {
  if (!n.attr.contains(key)) return nullptr;
  const nlohmann::json& a = n.attr[key];
  if (!a.is_object() || !a.contains(kind))
    throw IoError(n.Where() + ": attribute \"" + key + "\" has no \"" + kind + "\" value: " + a.dump().substr(0, 80));
  return &a[kind];
}

std::int64_t JsonInt(const nlohmann::json& v, const TfjsNode& n, const std::string& key) {
  try {
    if (v.is_string()) return std::stoll(v.get<std::string>());
    if (v.is_number_integer()) return v.get<std::int64_t>();
  } catch (const std::exception&) {
  }
  throw IoError(n.Where() + ": attribute \"" + key + "\": expected an integer, found " + v.dump());
}

}  // namespace

std::int64_t TfjsNode::Int(const std::string& key, std::int64_t fallback) const {
  const nlohmann::json* v = Field(*this, key, "i");
  return v ? JsonInt(*v, *this, key) : fallback;
}

double TfjsNode::Float(const std::string& key, double fallback) const {
  const nlohmann::json* v = Field(*this, key, "f");
  if (!v) return fallback;
  if (!v->is_number()) throw IoError(Where() + ": attribute \"" + key + "\": expected a number, found " + v->dump());
  return v->get<double>();
}

bool TfjsNode::Bool(const std::string& key, bool fallback) const {
  const nlohmann::json* v = Field(*this, key, "b");
  if (!v) return fallback;
  if (!v->is_boolean()) throw IoError(Where() + ": attribute \"" + key + "\": expected a bool, found " + v->dump());
  return v->get<bool>();
}

std::string TfjsNode::String(const std::string& key, const std::string& fallback) const {
  const nlohmann::json* v = Field(*this, key, "s");
  if (!v) return fallback;
  try {
    return DecodeBase64(v->get<std::string>());
  } catch (const std::exception& e) {
    throw IoError(Where() + ": attribute \"" + key + "\": " + e.what());
  }
}

std::vector<std::int64_t> TfjsNode::Ints(const std::string& key) const {
  const nlohmann::json* list = Field(*this, key, "list");
  std::vector<std::int64_t> out;
  if (!list || !list->contains("i")) return out;
  for (const auto& v : (*list)["i"]) out.push_back(JsonInt(v, *this, key));
  return out;
}

std::vector<std::string> TfjsNode::Strings(const std::string& key) const {
  const nlohmann::json* list = Field(*this, key, "list");
  std::vector<std::string> out;
  if (!list || !list->contains("s")) return out;
  try {
    for (const auto& v : (*list)["s"]) out.push_back(DecodeBase64(v.get<std::string>()));
  } catch (const std::exception& e) {
    throw IoError(Where() + ": attribute \"" + key + "\": " + e.what());
  }
  return out;
}

std::string TfjsNode::Type(const std::string& key, const std::string& fallback) const {
  const nlohmann::json* v = Field(*this, key, "type");
  return v && v->is_string() ? v->get<std::string>() : fallback;
}

std::vector<std::int64_t> TfjsNode::Shape(const std::string& key) const {
  const nlohmann::json* v = Field(*this, key, "shape");
  if (!v) throw IoError(Where() + ": no attribute \"" + key + "\"");
  std::vector<std::int64_t> dims;
  if (v->contains("dim"))
    for (const auto& d : (*v)["dim"]) dims.push_back(d.contains("size") ? JsonInt(d["size"], *this, key) : -1);
  return dims;
}

TfjsGraphModel TfjsGraphModel::Load(const std::string& model_json_path) {
  const nlohmann::json doc = detail::LoadJsonFile(model_json_path);
  TfjsGraphModel model;
  model.path_ = model_json_path;
  model.source_files_.push_back(model_json_path);
  if (!doc.is_object() || !doc.contains("modelTopology") || !doc["modelTopology"].contains("node") ||
      !doc["modelTopology"]["node"].is_array() || !doc.contains("weightsManifest"))
    throw IoError(model_json_path + ": not a TF.js graph model (expected \"modelTopology\".\"node\" and "
                  "\"weightsManifest\"); is this a layers model or another file?");
  if (doc.contains("format") && doc["format"] != "graph-model")
    throw IoError(model_json_path + ": format " + doc["format"].dump() + ", expected \"graph-model\"");
  model.signature_ = doc.value("signature", nlohmann::json::object());

  for (const auto& jn : doc["modelTopology"]["node"]) {
    TfjsNode n;
    n.source = model_json_path;
    if (!jn.contains("name") || !jn.contains("op"))
      throw IoError(model_json_path + ": node without \"name\" or \"op\": " + jn.dump().substr(0, 80));
    n.name = jn["name"].get<std::string>();
    n.op = jn["op"].get<std::string>();
    n.attr = jn.value("attr", nlohmann::json::object());
    for (const auto& in : jn.value("input", nlohmann::json::array())) {
      const std::string text = in.get<std::string>();
      if (!text.empty() && text[0] == '^') continue;  // control dependency: no data flows
      try {
        n.inputs.push_back(TensorName::Parse(text));
      } catch (const std::exception& e) {
        throw IoError(n.Where() + ": input " + e.what());
      }
    }
    model.node_index_[n.name] = model.nodes_.size();
    model.nodes_.push_back(std::move(n));
  }

  const std::filesystem::path dir = std::filesystem::path(model_json_path).parent_path();
  std::vector<WeightSpec> specs;
  std::vector<std::uint8_t> data;
  std::string data_name;
  for (const auto& group : doc["weightsManifest"]) {
    for (const auto& p : group.value("paths", nlohmann::json::array())) {
      const std::string shard = (dir / p.get<std::string>()).string();
      std::ifstream in(shard, std::ios::binary);
      if (!in) throw IoError(shard + ": weight shard of " + model_json_path + " cannot be read (run scripts/fetch_models.sh)");
      data.insert(data.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      model.source_files_.push_back(shard);
      data_name += (data_name.empty() ? "" : " + ") + shard;
    }
    for (const auto& w : group.value("weights", nlohmann::json::array())) specs.push_back(ParseWeightSpec(w, model_json_path));
  }
  model.weights_ = DecodeWeights(specs, data, data_name.empty() ? model_json_path + " (no shards)" : data_name);
  return model;
}

const TfjsNode* TfjsGraphModel::FindNode(const std::string& name) const {
  const auto it = node_index_.find(name);
  return it == node_index_.end() ? nullptr : &nodes_[it->second];
}

const Tensor* TfjsGraphModel::FindWeight(const std::string& name) const {
  const auto it = weights_.find(name);
  return it == weights_.end() ? nullptr : &it->second;
}

}  // namespace tcap::dnn
