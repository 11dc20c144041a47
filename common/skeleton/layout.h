#pragma once
/// @file Skeleton layouts as data: joints, detector limbs (PAF pairs) and kinematic parents.
/// Association, tracking and I/O take a layout instead of hard-wiring one.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tcap {

/// A skeleton layout. `limbs` are the detector's limb (PAF) pairs (A, B) in the detector's
/// file order; A indexes the rows of a PAF matrix and B its columns. `parents` is the
/// kinematic tree (-1 for the root), which may differ from the limb graph.
struct SkeletonLayout {
  std::string name;
  std::vector<std::string> joint_names;
  std::vector<int> parents;
  std::vector<std::pair<int, int>> limbs;
  /// Joint from which association grows a person through the limb graph (the most
  /// reliably detected joint of the torso).
  int root = 0;

  int joint_count() const { return static_cast<int>(joint_names.size()); }
  int limb_count() const { return static_cast<int>(limbs.size()); }
  /// Index of the joint called `joint_name`, or -1.
  int JointIndex(std::string_view joint_name) const;
  /// Checks internal consistency (sizes, indices in range, a tree, a connected limb graph).
  /// @throws std::invalid_argument describing the first problem found.
  void Validate() const;
};

/// The layout's joints ordered parents-first through the kinematic tree (root first).
std::vector<int> KinematicOrder(const SkeletonLayout& layout);

/// OpenPose BODY_25: 25 joints and its 26 PAF pairs in the network's order (FORMAT.md 1.1).
const SkeletonLayout& Body25Layout();
/// COCO-17 keypoints and the 19 limbs of the COCO skeleton.
const SkeletonLayout& Coco17Layout();
/// The 15-joint Shelf/Campus ground-truth layout (FORMAT.md 5).
const SkeletonLayout& Shelf15Layout();
/// The layout called `name` ("BODY25", "COCO17", "SHELF15"; case-insensitive), or nullptr.
const SkeletonLayout* FindLayout(std::string_view name);

}  // namespace tcap
