#include "edge/bootstrap/double_check_nms.h"

#include <algorithm>
#include <numeric>

namespace tcap {

std::vector<int> DoubleCheckNms(const std::vector<PartProposal>& proposals, double iou_threshold) {
  std::vector<int> order(proposals.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const PartProposal& p = proposals[a];
    const PartProposal& q = proposals[b];
    if (p.score != q.score) return p.score > q.score;
    if (p.person_id != q.person_id) return p.person_id < q.person_id;
    return static_cast<int>(p.part) < static_cast<int>(q.part);
  });
  std::vector<int> kept;
  for (int i : order) {
    const PartProposal& p = proposals[i];
    bool suppressed = false;
    for (int k : kept) {
      const PartProposal& q = proposals[k];
      const bool same_kind = (p.part == BodyPart::kFace) == (q.part == BodyPart::kFace);
      if ((q.person_id == p.person_id && q.part == p.part) ||
          (same_kind && IntersectionOverUnion(p.box, q.box) >= iou_threshold)) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) kept.push_back(i);
  }
  return kept;
}

}  // namespace tcap
