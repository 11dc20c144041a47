#include "tools/model_import/onnx_graph_builder.h"

#include <stdexcept>

namespace tcap::dnn {

OnnxGraphBuilder::OnnxGraphBuilder(const std::string& graph_name) { graph_.set_name(graph_name); }

std::string OnnxGraphBuilder::Unique(const std::string& base) {
  std::string name = base;
  for (int n = 1; used_.count(name); ++n) name = base + "__" + std::to_string(n);
  used_.insert(name);
  return name;
}

std::string OnnxGraphBuilder::AddInitializer(const std::string& base, const Tensor& t) {
  onnx::TensorProto* p = graph_.add_initializer();
  const std::string name = Unique(base);
  p->set_name(name);
  for (std::int64_t d : t.shape) p->add_dims(d);
  if (t.dtype == DataType::kFloat32) {
    p->set_data_type(onnx::TensorProto::FLOAT);
    p->set_raw_data(std::string(reinterpret_cast<const char*>(t.floats.data()), t.floats.size() * sizeof(float)));
  } else {
    p->set_data_type(onnx::TensorProto::INT64);
    p->set_raw_data(std::string(reinterpret_cast<const char*>(t.ints.data()), t.ints.size() * sizeof(std::int64_t)));
  }
  return name;
}

std::string OnnxGraphBuilder::AddEmptyInitializer(const std::string& base) {
  return AddInitializer(base, Tensor::Floats({0}, {}));
}

onnx::NodeProto& OnnxGraphBuilder::AddNode(const std::string& op, const std::vector<std::string>& inputs,
                                           const std::string& base) {
  onnx::NodeProto* node = graph_.add_node();
  node->set_op_type(op);
  const std::string name = Unique(base);
  node->set_name(name);
  for (const std::string& in : inputs) node->add_input(in);
  node->add_output(name);
  return *node;
}

std::string OnnxGraphBuilder::Transposed(const std::string& value, const std::vector<std::int64_t>& perm) {
  const auto key = std::make_pair(value, perm);
  const auto it = transposes_.find(key);
  if (it != transposes_.end()) return it->second;
  onnx::NodeProto& node = AddNode("Transpose", {value}, value + "/transpose");
  SetAttr(node, "perm", perm);
  return transposes_[key] = Output(node);
}

namespace {
void SetShape(onnx::ValueInfoProto* info, const std::string& name, const std::vector<std::int64_t>& shape) {
  info->set_name(name);
  auto* tensor = info->mutable_type()->mutable_tensor_type();
  tensor->set_elem_type(onnx::TensorProto::FLOAT);
  for (std::int64_t d : shape) tensor->mutable_shape()->add_dim()->set_dim_value(d);
}
}  // namespace

void OnnxGraphBuilder::AddInput(const std::string& name, const std::vector<std::int64_t>& shape) {
  SetShape(graph_.add_input(), name, shape);
}

void OnnxGraphBuilder::AddOutput(const std::string& name, const std::vector<std::int64_t>& shape) {
  SetShape(graph_.add_output(), name, shape);
}

void OnnxGraphBuilder::Rename(const std::string& from, const std::string& to) {
  for (onnx::NodeProto& node : *graph_.mutable_node()) {
    for (std::string& in : *node.mutable_input())
      if (in == from) in = to;
    for (std::string& out : *node.mutable_output())
      if (out == from) {
        out = to;
        node.set_name(to);  // OpenCV names a layer after its node: forward("<output name>")
      }
  }
  for (auto& [key, name] : transposes_)
    if (name == from) name = to;
  used_.insert(to);
}

bool OnnxGraphBuilder::IsNodeOutput(const std::string& value) const {
  for (const onnx::NodeProto& node : graph_.node())
    for (const std::string& out : node.output())
      if (out == value) return true;
  return false;
}

void OnnxGraphBuilder::RemoveDeadNodes() {
  for (bool changed = true; changed;) {
    std::set<std::string> used;
    for (const onnx::NodeProto& node : graph_.node()) used.insert(node.input().begin(), node.input().end());
    for (const onnx::ValueInfoProto& out : graph_.output()) used.insert(out.name());
    auto* nodes = graph_.mutable_node();
    const int before = nodes->size();
    for (int i = nodes->size() - 1; i >= 0; --i) {
      bool live = false;
      for (const std::string& out : nodes->Get(i).output()) live = live || used.count(out) > 0;
      if (!live) nodes->DeleteSubrange(i, 1);
    }
    changed = nodes->size() != before;
  }
  std::set<std::string> used;
  for (const onnx::NodeProto& node : graph_.node()) used.insert(node.input().begin(), node.input().end());
  auto* inits = graph_.mutable_initializer();
  for (int i = inits->size() - 1; i >= 0; --i)
    if (!used.count(inits->Get(i).name())) inits->DeleteSubrange(i, 1);
}

std::string OnnxGraphBuilder::Serialize(int opset, const std::string& producer_version) const {
  onnx::ModelProto model;
  model.set_ir_version(7);
  model.set_producer_name("tcap models import");
  model.set_producer_version(producer_version);
  onnx::OperatorSetIdProto* op_set = model.add_opset_import();
  op_set->set_domain("");
  op_set->set_version(opset);
  *model.mutable_graph() = graph_;
  std::string bytes;
  if (!model.SerializeToString(&bytes)) throw std::runtime_error("ONNX serialization failed (model over 2 GB?)");
  return bytes;
}

void SetAttr(onnx::NodeProto& node, const std::string& name, std::int64_t value) {
  onnx::AttributeProto* a = node.add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::INT);
  a->set_i(value);
}

void SetAttr(onnx::NodeProto& node, const std::string& name, float value) {
  onnx::AttributeProto* a = node.add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::FLOAT);
  a->set_f(value);
}

void SetAttr(onnx::NodeProto& node, const std::string& name, const std::string& value) {
  onnx::AttributeProto* a = node.add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::STRING);
  a->set_s(value);
}

void SetAttr(onnx::NodeProto& node, const std::string& name, const std::vector<std::int64_t>& values) {
  onnx::AttributeProto* a = node.add_attribute();
  a->set_name(name);
  a->set_type(onnx::AttributeProto::INTS);
  for (std::int64_t v : values) a->add_ints(v);
}

}  // namespace tcap::dnn
