#include "common/parts/part_observation.h"

namespace tcap {

std::string_view BodyPartName(BodyPart part) {
  switch (part) {
    case BodyPart::kLeftHand: return "left_hand";
    case BodyPart::kRightHand: return "right_hand";
    case BodyPart::kFace: return "face";
  }
  return "unknown";
}

int BodyPartKeypointCount(BodyPart part) { return part == BodyPart::kFace ? 68 : 21; }

}  // namespace tcap
