#pragma once
/// @file The double-check NMS of hand bootstrapping (Zhang et al., ICCV 2021, Section 4.2):
/// over the proposals of every person in one view, wherever two boxes overlap (IoU at or
/// above the threshold) only the proposal with the higher zeta + xi survives, and each
/// person's part keeps at most one proposal. A hand that several people's RoIs caught, or
/// that one person's left and right RoIs both caught, goes to the proposal whose two
/// modalities and two scales agree best.

#include <vector>

#include "common/parts/part_observation.h"

namespace tcap {

/// One candidate for NMS.
struct PartProposal {
  int person_id = -1;
  BodyPart part = BodyPart::kLeftHand;
  PixelBox box;
  double score = 0.0;  ///< zeta + xi
};

/// Indices of the proposals kept, best first. Proposals are visited by descending score
/// (ties: lower person id, then left hand, right hand, face, then input order); one is
/// kept unless its (person, part) is already kept or its box overlaps a kept box of the
/// same kind (hands with hands, faces with faces) with IoU >= iou_threshold.
std::vector<int> DoubleCheckNms(const std::vector<PartProposal>& proposals, double iou_threshold);

}  // namespace tcap
