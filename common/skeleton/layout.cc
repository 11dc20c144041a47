#include "common/skeleton/layout.h"

#include <algorithm>
#include <cctype>
#include <queue>
#include <stdexcept>

namespace tcap {

int SkeletonLayout::JointIndex(std::string_view joint_name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (joint_names[j] == joint_name) return j;
  return -1;
}

void SkeletonLayout::Validate() const {
  const int n = joint_count();
  auto fail = [&](const std::string& what) { throw std::invalid_argument("skeleton layout '" + name + "': " + what); };
  if (n == 0) fail("no joints");
  if (static_cast<int>(parents.size()) != n) fail("parents must have one entry per joint");
  if (root < 0 || root >= n) fail("root joint out of range");
  int roots = 0;
  for (int j = 0; j < n; ++j) {
    if (parents[j] == -1) ++roots;
    else if (parents[j] < 0 || parents[j] >= n || parents[j] == j) fail("parent of joint " + std::to_string(j) + " out of range");
  }
  if (roots != 1) fail("the kinematic tree must have exactly one root");
  for (int j = 0; j < n; ++j) {  // every joint reaches the root: no cycles
    int k = j, steps = 0;
    while (parents[k] != -1 && steps++ <= n) k = parents[k];
    if (steps > n) fail("the kinematic parents contain a cycle");
  }
  for (const auto& [a, b] : limbs)
    if (a < 0 || a >= n || b < 0 || b >= n || a == b) fail("limb (" + std::to_string(a) + ", " + std::to_string(b) + ") out of range");
  if (!limbs.empty()) {
    std::vector<bool> seen(n, false);
    std::queue<int> q;
    q.push(root);
    seen[root] = true;
    while (!q.empty()) {
      const int j = q.front();
      q.pop();
      for (const auto& [a, b] : limbs) {
        const int other = a == j ? b : (b == j ? a : -1);
        if (other >= 0 && !seen[other]) seen[other] = true, q.push(other);
      }
    }
    if (std::find(seen.begin(), seen.end(), false) != seen.end()) fail("the limb graph does not reach every joint from the root");
  }
}

std::vector<int> KinematicOrder(const SkeletonLayout& layout) {
  std::vector<int> order;
  for (int j = 0; j < layout.joint_count(); ++j)
    if (layout.parents[j] < 0) order.push_back(j);
  for (size_t i = 0; i < order.size(); ++i)
    for (int j = 0; j < layout.joint_count(); ++j)
      if (layout.parents[j] == order[i]) order.push_back(j);
  return order;
}

const SkeletonLayout& Body25Layout() {
  static const SkeletonLayout layout = [] {
    SkeletonLayout l;
    l.name = "BODY25";
    l.joint_names = {"Nose",   "Neck",      "RShoulder", "RElbow",    "RWrist", "LShoulder", "LElbow",
                     "LWrist", "MidHip",    "RHip",      "RKnee",     "RAnkle", "LHip",      "LKnee",
                     "LAnkle", "REye",      "LEye",      "REar",      "LEar",   "LBigToe",   "LSmallToe",
                     "LHeel",  "RBigToe",   "RSmallToe", "RHeel"};
    l.parents = {1, 8, 1, 2, 3, 1, 5, 6, -1, 8, 9, 10, 8, 12, 13, 0, 0, 15, 16, 14, 19, 14, 11, 22, 11};
    l.limbs = {{1, 8},   {9, 10},  {10, 11}, {8, 9},   {8, 12},  {12, 13}, {13, 14}, {1, 2},  {2, 3},
               {3, 4},   {2, 17},  {1, 5},   {5, 6},   {6, 7},   {5, 18},  {1, 0},   {0, 15}, {0, 16},
               {15, 17}, {16, 18}, {14, 19}, {19, 20}, {14, 21}, {11, 22}, {22, 23}, {11, 24}};
    l.root = 1;  // the neck: detected in nearly every view and linked to head, arms and torso
    l.Validate();
    return l;
  }();
  return layout;
}

const SkeletonLayout& Coco17Layout() {
  static const SkeletonLayout layout = [] {
    SkeletonLayout l;
    l.name = "COCO17";
    l.joint_names = {"Nose",      "LEye",   "REye",   "LEar",  "REar",  "LShoulder", "RShoulder", "LElbow", "RElbow",
                     "LWrist",    "RWrist", "LHip",   "RHip",  "LKnee", "RKnee",     "LAnkle",    "RAnkle"};
    // No neck or pelvis in COCO: the tree hangs off the left hip.
    l.parents = {5, 0, 0, 1, 2, 11, 5, 5, 6, 7, 8, -1, 11, 11, 12, 13, 14};
    l.limbs = {{15, 13}, {13, 11}, {16, 14}, {14, 12}, {11, 12}, {5, 11}, {6, 12}, {5, 6}, {5, 7}, {6, 8},
               {7, 9},   {8, 10},  {1, 2},   {0, 1},   {0, 2},   {1, 3},  {2, 4},  {3, 5}, {4, 6}};
    l.root = 5;
    l.Validate();
    return l;
  }();
  return layout;
}

const SkeletonLayout& Shelf15Layout() {
  static const SkeletonLayout layout = [] {
    SkeletonLayout l;
    l.name = "SHELF15";
    l.joint_names = {"RAnkle", "RKnee",  "RHip",   "LHip",      "LKnee",   "LAnkle",  "RWrist", "RElbow",
                     "RShoulder", "LShoulder", "LElbow", "LWrist", "BottomHead", "TopHead", "Pelvis"};
    l.parents = {1, 2, 14, 14, 3, 4, 7, 8, 12, 12, 9, 10, 14, 12, -1};
    l.limbs = {{9, 10}, {8, 7}, {10, 11}, {7, 6}, {3, 4}, {2, 1}, {4, 5}, {1, 0}, {12, 13}, {12, 14},
               {12, 8}, {12, 9}, {14, 2}, {14, 3}};
    l.root = 14;
    l.Validate();
    return l;
  }();
  return layout;
}

const SkeletonLayout* FindLayout(std::string_view name) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  upper.erase(std::remove(upper.begin(), upper.end(), '_'), upper.end());
  upper.erase(std::remove(upper.begin(), upper.end(), '-'), upper.end());
  if (upper == "BODY25") return &Body25Layout();
  if (upper == "COCO17" || upper == "COCO") return &Coco17Layout();
  if (upper == "SHELF15" || upper == "SHELF") return &Shelf15Layout();
  return nullptr;
}

}  // namespace tcap
