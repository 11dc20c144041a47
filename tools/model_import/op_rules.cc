#include "tools/model_import/op_rules.h"

#include <stdexcept>

#include "common/io/io_error.h"

namespace tcap::dnn::detail {
namespace {

/// The one message for an op outside the table or without a converter: both passes give it.
[[noreturn]] void FailUnsupported(const TfjsNode& node) {
  Fail(node, "op not supported by the importer; cut the graph before it (the recipe's outputs in models/recipes.json)");
}

/// The rule of `node`'s op. @throws IoError naming the node for an unknown op.
const OpRule& RuleOf(const TfjsNode& node) {
  const OpRules& rules = SupportedOps();
  const auto it = rules.find(node.op);
  if (it == rules.end()) FailUnsupported(node);
  return it->second;
}

}  // namespace

void AddOps(OpRules& rules, std::initializer_list<const char*> ops, const OpRule& rule) {
  for (const char* op : ops) {
    if (!rule.infer) throw std::logic_error(std::string("op rule of ") + op + " has no inference");
    if (!rules.emplace(op, rule).second) throw std::logic_error(std::string("op ") + op + " is registered twice");
  }
}

const OpRules& SupportedOps() {
  static const OpRules rules = [] {
    OpRules r;
    RegisterNnOps(r);
    RegisterTensorOps(r);
    return r;
  }();
  return rules;
}

InferFn InferenceOf(const TfjsNode& node) { return RuleOf(node).infer; }

OpConverter ConverterOf(const TfjsNode& node) {
  const OpConverter convert = RuleOf(node).convert;
  if (!convert) FailUnsupported(node);
  return convert;
}

void Fail(const TfjsNode& n, const std::string& what) { throw IoError(n.Where() + ": " + what); }

const StaticInfo& In(const TfjsNode& n, const std::vector<const StaticInfo*>& in, size_t i) {
  if (i >= in.size()) Fail(n, "expects at least " + std::to_string(i + 1) + " inputs, has " + std::to_string(in.size()));
  return *in[i];
}

const Tensor& ConstIn(const TfjsNode& n, const std::vector<const StaticInfo*>& in, size_t i, const char* what) {
  const StaticInfo& s = In(n, in, i);
  if (!s.value) Fail(n, std::string("input ") + std::to_string(i) + " (" + what + ") must be constant at a fixed input size");
  return *s.value;
}

std::int64_t NormalizeAxis(const TfjsNode& n, std::int64_t axis, std::int64_t rank) {
  const std::int64_t a = axis < 0 ? axis + rank : axis;
  if (a < 0 || a >= rank) Fail(n, "axis " + std::to_string(axis) + " out of range for rank " + std::to_string(rank));
  return a;
}

StaticInfo Like(const StaticInfo& s) {
  StaticInfo out;
  out.dtype = s.dtype;
  out.shape = s.shape;
  return out;
}

}  // namespace tcap::dnn::detail
