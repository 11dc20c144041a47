#pragma once
/// @file Writes an ONNX graph (onnx.proto3 through Debian's libonnx-dev classes): unique
/// value names, float and int64 initializers, nodes with attributes, and cached layout
/// transposes. The importer's only contact with protobuf.

#include <onnx/onnx_pb.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tools/model_import/tensor.h"

namespace tcap::dnn {

/// Builds one onnx::GraphProto; Serialize() wraps it in a ModelProto.
class OnnxGraphBuilder {
 public:
  explicit OnnxGraphBuilder(const std::string& graph_name);

  /// A value name not used yet, derived from `base` (TF node names are kept for reading).
  std::string Unique(const std::string& base);
  /// Adds `t` as an initializer: FLOAT for float tensors, INT64 for int tensors (the type
  /// ONNX wants for shapes, pads and sizes). Returns its name.
  std::string AddInitializer(const std::string& base, const Tensor& t);
  /// An empty float initializer (the absent roi/scales inputs of Resize).
  std::string AddEmptyInitializer(const std::string& base);
  /// Adds a node with one output named Unique(base); returns it so that attributes can be set.
  onnx::NodeProto& AddNode(const std::string& op, const std::vector<std::string>& inputs, const std::string& base);
  /// The single output of `node`.
  static const std::string& Output(const onnx::NodeProto& node) { return node.output(0); }
  /// `value` transposed by `perm` (ONNX Transpose); one node per (value, perm), reused.
  std::string Transposed(const std::string& value, const std::vector<std::int64_t>& perm);

  void AddInput(const std::string& name, const std::vector<std::int64_t>& shape);
  void AddOutput(const std::string& name, const std::vector<std::int64_t>& shape);
  /// Gives value `from` the name `to` everywhere (graph outputs get the recipe's names).
  void Rename(const std::string& from, const std::string& to);
  /// True when a node produces `value` (it is neither an input nor an initializer).
  bool IsNodeOutput(const std::string& value) const;

  /// Removes the nodes whose outputs nothing consumes (left by collapsed reshape chains)
  /// and the initializers no node reads.
  void RemoveDeadNodes();

  int node_count() const { return graph_.node_size(); }
  /// The ModelProto bytes: IR version 7, opset `opset` of the default domain.
  std::string Serialize(int opset, const std::string& producer_version) const;

 private:
  onnx::GraphProto graph_;
  std::set<std::string> used_;
  std::map<std::pair<std::string, std::vector<std::int64_t>>, std::string> transposes_;
};

/// Attribute setters for onnx::NodeProto.
void SetAttr(onnx::NodeProto& node, const std::string& name, std::int64_t value);
void SetAttr(onnx::NodeProto& node, const std::string& name, float value);
void SetAttr(onnx::NodeProto& node, const std::string& name, const std::string& value);
void SetAttr(onnx::NodeProto& node, const std::string& name, const std::vector<std::int64_t>& values);

}  // namespace tcap::dnn
