#pragma once
/// @file Internal to the importer: the state of one TF.js -> ONNX conversion that the op
/// converters (nn_ops.cc, tensor_ops.cc; looked up in op_rules.h) share.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tools/model_import/onnx_graph_builder.h"
#include "tools/model_import/static_info.h"
#include "tools/model_import/tfjs_graph_model.h"
#include "tools/model_import/tfjs_to_onnx.h"

namespace tcap::dnn::detail {

/// Element order of an emitted tensor: TF's own, or NCHW for a TF NHWC 4-D tensor.
enum class Layout { kTf, kNchw };

/// A TF tensor as the ONNX graph holds it.
struct Value {
  std::string key;               ///< the TF tensor ("node" or "node:i") it was emitted for
  std::string name;              ///< the ONNX value name
  Layout layout = Layout::kTf;
  std::vector<std::int64_t> shape;  ///< the TF shape (NHWC for 4-D)
  /// When this value is a pure reshape: the TF key of the value the reshape chain started
  /// from, so that a chain that comes back to that shape collapses to it.
  std::string reshape_base;
};

/// One conversion: static infos and emitted values are computed on demand, walking back
/// from the requested outputs, so only the cut subgraph is touched and no dead node is written.
class Converter {
 public:
  Converter(const TfjsGraphModel& model, const ConversionOptions& options);
  ConversionResult Run();

  const ConversionOptions& options() const { return options_; }
  OnnxGraphBuilder& builder() { return builder_; }

  /// Static info of a TF tensor. @throws IoError for a tensor not in the model.
  const StaticInfo& Info(const TensorName& t);
  /// Static info of output 0 of `node`.
  const StaticInfo& Info(const TfjsNode& node) { return Info(TensorName{node.name, 0}); }
  /// The emitted value of a TF tensor (constants become initializers in TF order).
  const Value& Emit(const TensorName& t);
  /// The emitted value whose key is `key` (it must have been emitted).
  const Value& Emitted(const std::string& key) const { return values_.at(key); }

  /// Input `i` of `node`, which must be constant; `what` names it in the message.
  const Tensor& ConstInput(const TfjsNode& node, size_t i, const char* what);
  /// True when input `i` of `node` is a constant.
  bool IsConstInput(const TfjsNode& node, size_t i);

  /// `v` in TF element order (a Transpose(0,2,3,1) for NCHW values).
  std::string AsTf(const Value& v);
  /// `v` as NCHW (a Transpose(0,3,1,2) for 4-D values in TF order).
  /// @throws IoError naming `node` when `v` is not 4-D.
  std::string AsNchw(const Value& v, const TfjsNode& node);
  /// A constant used as is (TF order).
  std::string Constant(const Tensor& t, const std::string& base) { return builder_.AddInitializer(base, t); }
  /// A constant that broadcasts against NHWC tensors, rewritten to broadcast the same way
  /// against the NCHW form: padded to rank 4 and transposed ([C] -> [1,C,1,1]).
  std::string NchwConstant(const Tensor& t, const std::string& base, const TfjsNode& node);
  /// Operand `i` of `node` for an elementwise op: constants as NchwConstant or as is,
  /// others as AsNchw or AsTf.
  std::string Operand(const TfjsNode& node, size_t i, bool nchw);
  /// True when some non-constant input of `node` among `inputs` is held NCHW.
  bool AnyNchwInput(const TfjsNode& node, size_t first, size_t last);

  /// Applies activation `kind` (Relu, Relu6, Sigmoid, Tanh, Elu, LeakyRelu, Prelu, Abs,
  /// Exp, Neg, Sqrt) to `x`; `alpha` is the Prelu slope (TF shape). Returns the output name;
  /// `base` names the node.
  std::string Activation(const TfjsNode& node, const std::string& kind, const std::string& x, Layout layout,
                         const Tensor* alpha, const std::string& base);

  /// A Value for output 0 of `node`.
  Value Make(const TfjsNode& node, const std::string& name, Layout layout);

 private:
  const TfjsGraphModel& model_;
  const ConversionOptions& options_;
  OnnxGraphBuilder builder_;
  std::map<std::string, StaticInfo> infos_;
  std::set<std::string> in_progress_;
  std::map<std::string, Value> values_;
  std::map<std::string, int> tf_ops_;
  std::set<std::string> visited_nodes_;
};

}  // namespace tcap::dnn::detail
