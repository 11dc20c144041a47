#include "tools/model_import/tfjs_to_onnx.h"

#include <stdexcept>

#include "tools/model_import/converter.h"
#include "tools/model_import/op_rules.h"
#include "common/io/io_error.h"

namespace tcap::dnn {

void ConversionOptions::Validate() const {
  if (input_height <= 0) throw std::invalid_argument("ConversionOptions.input_height must be positive");
  if (input_width <= 0) throw std::invalid_argument("ConversionOptions.input_width must be positive");
  if (input_name.empty()) throw std::invalid_argument("ConversionOptions.input_name must not be empty");
  if (outputs.empty()) throw std::invalid_argument("ConversionOptions.outputs must name at least one tensor");
  std::set<std::string> names{input_name};
  for (const CutTensor& c : outputs) {
    if (c.tensor.empty() || c.name.empty())
      throw std::invalid_argument("ConversionOptions.outputs: every output needs a tensor and a name");
    if (!names.insert(c.name).second)
      throw std::invalid_argument("ConversionOptions.outputs: name \"" + c.name + "\" is used twice");
  }
}

namespace detail {

Converter::Converter(const TfjsGraphModel& model, const ConversionOptions& options)
    : model_(model), options_(options), builder_("tcap_import") {}

const StaticInfo& Converter::Info(const TensorName& t) {
  const std::string key = t.Key();
  if (const auto it = infos_.find(key); it != infos_.end()) return it->second;
  const TfjsNode* node = model_.FindNode(t.node);
  if (!node) throw IoError(model_.path() + ": no node \"" + t.node + "\" (a cut tensor or an input of the cut graph)");
  if (!in_progress_.insert(node->name).second)
    throw IoError(node->Where() + ": the graph has a cycle here (a while loop?); cut before it");
  std::vector<const StaticInfo*> inputs;
  for (const TensorName& in : node->inputs) inputs.push_back(&Info(in));
  std::vector<std::int64_t> placeholder_shape;
  if (node->op == "Placeholder") {
    const auto dims = node->Shape("shape");
    if (dims.size() != 4 || dims[3] <= 0)
      throw IoError(node->Where() + ": the input must be an NHWC image of known channels, is " + ShapeString(dims));
    placeholder_shape = {1, options_.input_height, options_.input_width, dims[3]};
  }
  std::vector<StaticInfo> outs = InferStaticInfo(model_, *node, inputs, placeholder_shape);
  in_progress_.erase(node->name);
  if (visited_nodes_.insert(node->name).second) ++tf_ops_[node->op];
  for (size_t k = 0; k < outs.size(); ++k) infos_[TensorName{node->name, static_cast<int>(k)}.Key()] = std::move(outs[k]);
  const auto it = infos_.find(key);
  if (it == infos_.end()) throw IoError(node->Where() + ": has no output " + std::to_string(t.index));
  return it->second;
}

const Value& Converter::Emit(const TensorName& t) {
  const std::string key = t.Key();
  if (const auto it = values_.find(key); it != values_.end()) return it->second;
  const StaticInfo& info = Info(t);
  const TfjsNode& node = *model_.FindNode(t.node);
  Value v;
  if (info.value) {
    v = Value{key, Constant(*info.value, node.name), Layout::kTf, info.shape, ""};
  } else {
    if (t.index != 0) throw IoError(node.Where() + ": output " + std::to_string(t.index) + " is not supported");
    v = ConverterOf(node)(*this, node);
  }
  return values_[key] = std::move(v);
}

const Tensor& Converter::ConstInput(const TfjsNode& node, size_t i, const char* what) {
  if (i >= node.inputs.size()) throw IoError(node.Where() + ": missing input " + std::to_string(i) + " (" + what + ")");
  const StaticInfo& s = Info(node.inputs[i]);
  if (!s.value) throw IoError(node.Where() + ": input " + std::to_string(i) + " (" + what + ") must be a constant");
  return *s.value;
}

bool Converter::IsConstInput(const TfjsNode& node, size_t i) { return Info(node.inputs.at(i)).value.has_value(); }

std::string Converter::AsTf(const Value& v) {
  return v.layout == Layout::kNchw ? builder_.Transposed(v.name, {0, 2, 3, 1}) : v.name;
}

std::string Converter::AsNchw(const Value& v, const TfjsNode& node) {
  if (v.layout == Layout::kNchw) return v.name;
  if (v.shape.size() != 4)
    throw IoError(node.Where() + ": needs a 4-D NHWC input, has " + ShapeString(v.shape) + " (from \"" + v.key + "\")");
  return builder_.Transposed(v.name, {0, 3, 1, 2});
}

std::string Converter::NchwConstant(const Tensor& t, const std::string& base, const TfjsNode& node) {
  if (t.shape.empty()) return Constant(t, base);
  if (t.shape.size() > 4) throw IoError(node.Where() + ": constant of rank " + std::to_string(t.shape.size()) + " on an image");
  Tensor padded = t;
  padded.shape.insert(padded.shape.begin(), 4 - t.shape.size(), 1);
  return Constant(Transpose(padded, {0, 3, 1, 2}), base);
}

bool Converter::AnyNchwInput(const TfjsNode& node, size_t first, size_t last) {
  for (size_t i = first; i < last && i < node.inputs.size(); ++i)
    if (!IsConstInput(node, i) && Emit(node.inputs[i]).layout == Layout::kNchw) return true;
  return false;
}

std::string Converter::Operand(const TfjsNode& node, size_t i, bool nchw) {
  const StaticInfo& s = Info(node.inputs.at(i));
  const std::string base = node.inputs[i].node;
  if (s.value) return nchw ? NchwConstant(*s.value, base, node) : Constant(*s.value, base);
  const Value& v = Emit(node.inputs[i]);
  return nchw ? AsNchw(v, node) : AsTf(v);
}

std::string Converter::Activation(const TfjsNode& node, const std::string& kind, const std::string& x, Layout layout,
                                  const Tensor* alpha, const std::string& base) {
  static const std::map<std::string, std::string> kPlain = {{"Relu", "Relu"}, {"Sigmoid", "Sigmoid"}, {"Tanh", "Tanh"},
                                                           {"Abs", "Abs"},   {"Exp", "Exp"},         {"Neg", "Neg"},
                                                           {"Sqrt", "Sqrt"}};
  if (const auto it = kPlain.find(kind); it != kPlain.end())
    return OnnxGraphBuilder::Output(builder_.AddNode(it->second, {x}, base));
  if (kind == "Relu6") {
    if (options_.clip_as_attributes) {
      onnx::NodeProto& clip = builder_.AddNode("Clip", {x}, base);
      SetAttr(clip, "min", 0.0f);
      SetAttr(clip, "max", 6.0f);
      return OnnxGraphBuilder::Output(clip);
    }
    const std::string lo = Constant(Tensor::Floats({}, {0.0f}), base + "/min");
    const std::string hi = Constant(Tensor::Floats({}, {6.0f}), base + "/max");
    return OnnxGraphBuilder::Output(builder_.AddNode("Clip", {x, lo, hi}, base));
  }
  if (kind == "Elu") {
    onnx::NodeProto& elu = builder_.AddNode("Elu", {x}, base);
    SetAttr(elu, "alpha", 1.0f);
    return OnnxGraphBuilder::Output(elu);
  }
  if (kind == "LeakyRelu") {
    onnx::NodeProto& leaky = builder_.AddNode("LeakyRelu", {x}, base);
    // Fused TF.js ops carry "leakyrelu_alpha", the plain op "alpha"; TF's default is 0.2.
    SetAttr(leaky, "alpha", static_cast<float>(node.Float("leakyrelu_alpha", node.Float("alpha", 0.2))));
    return OnnxGraphBuilder::Output(leaky);
  }
  if (kind == "Prelu") {
    if (!alpha) throw IoError(node.Where() + ": Prelu without a constant alpha");
    const std::string slope =
        layout == Layout::kNchw ? NchwConstant(*alpha, base + "/alpha", node) : Constant(*alpha, base + "/alpha");
    return OnnxGraphBuilder::Output(builder_.AddNode("PRelu", {x, slope}, base));
  }
  throw IoError(node.Where() + ": activation \"" + kind + "\" is not supported");
}

Value Converter::Make(const TfjsNode& node, const std::string& name, Layout layout) {
  return Value{node.name, name, layout, Info(node).shape, ""};
}

ConversionResult Converter::Run() {
  ConversionResult result;
  std::vector<std::string> names;
  std::vector<std::vector<std::int64_t>> shapes;
  for (const CutTensor& cut : options_.outputs) {
    TensorName t;
    try {
      t = TensorName::Parse(cut.tensor);
    } catch (const std::invalid_argument& e) {
      throw IoError(model_.path() + ": output \"" + cut.name + "\": " + e.what());
    }
    if (!model_.FindNode(t.node))
      throw IoError(model_.path() + ": output \"" + cut.name + "\": no tensor \"" + cut.tensor +
                    "\" in the model (check the recipe's outputs)");
    if (Info(t).value)
      throw IoError(model_.path() + ": output \"" + cut.name + "\": tensor \"" + cut.tensor + "\" is a constant");
    names.push_back(AsTf(Emit(t)));
    shapes.push_back(Info(t).shape);
  }
  // Name the outputs only now: renaming earlier would leave stale names in emitted values.
  std::set<std::string> claimed;
  std::vector<std::pair<std::string, std::string>> renames;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& want = options_.outputs[i].name;
    if (builder_.IsNodeOutput(names[i]) && claimed.insert(names[i]).second) {
      renames.emplace_back(names[i], want);
    } else {
      const std::string got = OnnxGraphBuilder::Output(builder_.AddNode("Identity", {names[i]}, want));
      if (got != want) throw IoError(model_.path() + ": output name \"" + want + "\" clashes with a tensor of the graph");
    }
  }
  for (const auto& [from, to] : renames) builder_.Rename(from, to);
  for (size_t i = 0; i < names.size(); ++i) {
    builder_.AddOutput(options_.outputs[i].name, shapes[i]);
    result.outputs.emplace_back(options_.outputs[i].name, shapes[i]);
  }
  builder_.RemoveDeadNodes();
  result.input_name = options_.input_name;
  for (const auto& [key, v] : values_)
    if (model_.FindNode(TensorName::Parse(key).node)->op == "Placeholder")
      result.input_shape = {v.shape[0], v.shape[3], v.shape[1], v.shape[2]};
  if (result.input_shape.empty()) throw IoError(model_.path() + ": the cut outputs do not depend on the input");
  result.onnx_bytes = builder_.Serialize(11, "1");
  result.onnx_nodes = builder_.node_count();
  result.tf_nodes = static_cast<int>(visited_nodes_.size());
  result.tf_ops = tf_ops_;
  return result;
}

}  // namespace detail

ConversionResult ConvertToOnnx(const TfjsGraphModel& model, const ConversionOptions& options) {
  options.Validate();
  detail::Converter converter(model, options);
  return converter.Run();
}

}  // namespace tcap::dnn
