#pragma once
/// @file Internal to the importer: the one table of the TF ops it supports. Each op has a
/// rule holding its static inference (shapes and folded values, static_info.h) and, unless
/// the op only ever becomes a constant, its ONNX converter (converter.h). The static pass
/// and the converter both look ops up here, so an op is added once, in the registration of
/// its family (nn_ops.cc, tensor_ops.cc), with its inference and conversion side by side.

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "tools/model_import/static_info.h"
#include "tools/model_import/tfjs_graph_model.h"

namespace tcap::dnn::detail {

/// What the inference of one node sees (the arguments of InferStaticInfo).
struct InferInputs {
  const TfjsGraphModel& model;
  const TfjsNode& node;
  const std::vector<const StaticInfo*>& inputs;
  const std::vector<std::int64_t>& placeholder_shape;
};

/// The static infos of every output of a node.
using InferFn = std::vector<StaticInfo> (*)(const InferInputs&);

class Converter;
struct Value;
/// Emits the ONNX value of one TF node (output 0).
using OpConverter = Value (*)(Converter&, const TfjsNode&);

/// What the importer knows of one TF op.
struct OpRule {
  InferFn infer = nullptr;  ///< always set: every supported op is inferred
  /// Null for the ops that are only folded (Const, Shape, StridedSlice...): met with a
  /// value that is not constant, such an op is unsupported.
  OpConverter convert = nullptr;
};

/// Op name -> rule.
using OpRules = std::map<std::string, OpRule>;

/// Adds `rule` under each name of `ops`.
/// @throws std::logic_error naming the op when it is already registered or the rule has no
/// inference: each op has exactly one rule.
void AddOps(OpRules& rules, std::initializer_list<const char*> ops, const OpRule& rule);

/// The rules of convolutions, pooling, activations, MatMul, Mean, Resize, DepthToSpace.
void RegisterNnOps(OpRules& rules);
/// The rules of constants, the input, identities and casts, shape arithmetic, elementwise
/// arithmetic, reshapes, Concat, Pad.
void RegisterTensorOps(OpRules& rules);

/// Every supported op: the families' registrations, built once.
const OpRules& SupportedOps();

/// The inference of `node`'s op.
/// @throws IoError naming the node when the importer does not know the op.
InferFn InferenceOf(const TfjsNode& node);
/// The converter of `node`'s op.
/// @throws IoError naming the node, as InferenceOf does, when the op is unknown or has no
/// converter.
OpConverter ConverterOf(const TfjsNode& node);

// Helpers of the families' inferences.

/// @throws IoError "<node>: <what>".
[[noreturn]] void Fail(const TfjsNode& n, const std::string& what);
/// Input `i`. @throws IoError naming the node when it has fewer inputs.
const StaticInfo& In(const TfjsNode& n, const std::vector<const StaticInfo*>& in, size_t i);
/// The value of input `i`, which must be constant (a shape, an axis, an amount of padding);
/// `what` names it in the message.
const Tensor& ConstIn(const TfjsNode& n, const std::vector<const StaticInfo*>& in, size_t i, const char* what);
/// `axis` in [0, rank) (negative counts from the end). @throws IoError when out of range.
std::int64_t NormalizeAxis(const TfjsNode& n, std::int64_t axis, std::int64_t rank);
/// The dtype and shape of `s`, without its value.
StaticInfo Like(const StaticInfo& s);

}  // namespace tcap::dnn::detail
