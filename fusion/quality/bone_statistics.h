#pragma once
/// @file Bone-length rigidity and left/right symmetry of one track. The bones are the
/// layout's kinematic tree (one per non-root joint, to its parent), so the figures work
/// for any layout; the head segments (nose-eye, eye-ear) are short and not rigid, so
/// their CVs are larger than a limb's and are best read per bone.

#include <string>
#include <utility>
#include <vector>

#include "fusion/quality/track_samples.h"

namespace tcap::quality {

/// The layout's bones as (parent, child) joints, in child order.
std::vector<std::pair<int, int>> LayoutBones(const SkeletonLayout& layout);

/// The mirrored pairs among `bones` (indices into it), left first: bones whose joint
/// names become each other's when a leading "L" is swapped for "R" (BODY_25, COCO-17 and
/// SHELF15 name sides that way). A bone that is its own mirror (shoulder to shoulder) is
/// in no pair.
std::vector<std::pair<int, int>> MirroredBonePairs(const SkeletonLayout& layout, const std::vector<std::pair<int, int>>& bones);

/// Lengths of every layout bone over the track's frames where both joints are estimated.
std::vector<BoneStats> MeasureBones(const SkeletonLayout& layout, const TrackSamples& track);

/// Asymmetry of every mirrored bone pair over the track's frames (SymmetryStats).
std::vector<SymmetryStats> MeasureSymmetry(const SkeletonLayout& layout, const TrackSamples& track);

}  // namespace tcap::quality
