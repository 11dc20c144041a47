#include "tools/model_import/static_info.h"

#include <algorithm>
#include <stdexcept>

#include "tools/model_import/op_rules.h"

namespace tcap::dnn {

std::pair<std::int64_t, std::int64_t> SpatialAttr(const TfjsNode& n, const std::string& key) {
  const auto v = n.Ints(key);
  if (v.empty()) return {1, 1};
  if (v.size() != 4 || v[0] != 1 || v[3] != 1) detail::Fail(n, key + " must be [1,h,w,1] (NHWC)");
  return {v[1], v[2]};
}

std::vector<std::int64_t> BroadcastShapes(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
  const size_t rank = std::max(a.size(), b.size());
  std::vector<std::int64_t> out(rank);
  for (size_t k = 0; k < rank; ++k) {
    const std::int64_t da = k < a.size() ? a[a.size() - 1 - k] : 1, db = k < b.size() ? b[b.size() - 1 - k] : 1;
    if (da != db && da != 1 && db != 1)
      throw std::invalid_argument("shapes " + ShapeString(a) + " and " + ShapeString(b) + " do not broadcast");
    out[rank - 1 - k] = da == 1 ? db : da;
  }
  return out;
}

std::vector<StaticInfo> InferStaticInfo(const TfjsGraphModel& model, const TfjsNode& n,
                                        const std::vector<const StaticInfo*>& in,
                                        const std::vector<std::int64_t>& placeholder_shape) {
  return detail::InferenceOf(n)(detail::InferInputs{model, n, in, placeholder_shape});
}

}  // namespace tcap::dnn
