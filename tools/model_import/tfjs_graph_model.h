#pragma once
/// @file Reader of TF.js graph models (model.json + .bin shards, format "graph-model" of
/// tensorflowjs_converter): the GraphDef node list of `modelTopology` and the decoded
/// weights of `weightsManifest`.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/model_import/tensor.h"

namespace tcap::dnn {

/// A tensor reference "node:index" as GraphDef inputs write it ("node" means index 0).
struct TensorName {
  std::string node;
  int index = 0;
  /// Parses "conv/BiasAdd", "TopKV2:1". @throws std::invalid_argument on "" or "^ctrl".
  static TensorName Parse(const std::string& text);
  /// "node" for index 0, else "node:index": the canonical spelling.
  std::string Key() const;
};

/// One GraphDef node. Attribute values are kept as model.json holds them (the JSON form of
/// tensorflow.AttrValue); the accessors decode them and throw IoError naming the model file,
/// the node and the attribute when a value has the wrong form.
struct TfjsNode {
  std::string name;
  std::string op;
  std::vector<TensorName> inputs;  ///< data inputs; control inputs ("^x") are dropped
  nlohmann::json attr;             ///< {"strides": {"list": {"i": ["1","2","2","1"]}}, ...}
  std::string source;              ///< the model.json path, for messages

  bool HasAttr(const std::string& key) const { return attr.contains(key); }
  /// Attribute "i" (an int64 written as a string in JSON), or `fallback` when absent.
  std::int64_t Int(const std::string& key, std::int64_t fallback) const;
  /// Attribute "f", or `fallback` when absent.
  double Float(const std::string& key, double fallback) const;
  /// Attribute "b", or `fallback` when absent.
  bool Bool(const std::string& key, bool fallback) const;
  /// Attribute "s" (base64 in JSON), decoded, or `fallback` when absent.
  std::string String(const std::string& key, const std::string& fallback) const;
  /// Attribute "list" of "i"; empty when absent.
  std::vector<std::int64_t> Ints(const std::string& key) const;
  /// Attribute "list" of "s", each base64-decoded; empty when absent.
  std::vector<std::string> Strings(const std::string& key) const;
  /// Attribute "type" ("DT_FLOAT", ...), or `fallback` when absent.
  std::string Type(const std::string& key, const std::string& fallback) const;
  /// Attribute "shape": its dims (-1 = unknown). @throws IoError when absent.
  std::vector<std::int64_t> Shape(const std::string& key) const;
  /// "<model.json>: node \"<name>\" (<op>)": the prefix of every message about this node.
  std::string Where() const;
};

/// Decodes standard base64 (TF.js writes attribute strings that way).
/// @throws std::invalid_argument on a character outside the alphabet.
std::string DecodeBase64(const std::string& text);

/// A loaded TF.js graph model.
class TfjsGraphModel {
 public:
  /// Reads `model_json_path` and its weight shards (paths relative to the model.json folder,
  /// concatenated in manifest order).
  /// @throws IoError naming the file: unreadable or invalid JSON, not a graph model, a
  /// missing shard, a shard whose size disagrees with the manifest (naming the weight), or a
  /// node or weight entry of the wrong form.
  static TfjsGraphModel Load(const std::string& model_json_path);

  const std::string& path() const { return path_; }
  /// model.json followed by the shard files: what the model was read from.
  const std::vector<std::string>& source_files() const { return source_files_; }
  const std::vector<TfjsNode>& nodes() const { return nodes_; }
  /// The node called `name`, or nullptr.
  const TfjsNode* FindNode(const std::string& name) const;
  /// The decoded weight called `name` (Const nodes take their value from it), or nullptr.
  const Tensor* FindWeight(const std::string& name) const;
  /// The model.json "signature" object (may be empty).
  const nlohmann::json& signature() const { return signature_; }

 private:
  std::string path_;
  std::vector<std::string> source_files_;
  std::vector<TfjsNode> nodes_;
  std::map<std::string, size_t> node_index_;
  std::map<std::string, Tensor> weights_;
  nlohmann::json signature_;
};

}  // namespace tcap::dnn
