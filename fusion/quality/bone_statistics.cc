#include "fusion/quality/bone_statistics.h"

#include <cctype>
#include <cmath>
#include <limits>

#include "fusion/quality/sample_statistics.h"

namespace tcap::quality {
namespace {

/// "LKnee" <-> "RKnee"; names without a side prefix stay as they are.
std::string MirrorName(const std::string& name) {
  std::string mirrored = name;
  if (name.size() >= 2 && std::isupper(static_cast<unsigned char>(name[1])))
    mirrored[0] = name[0] == 'L' ? 'R' : name[0] == 'R' ? 'L' : name[0];
  return mirrored;
}

bool IsFaceKeypoint(const std::string& name) {
  return name == "Nose" || name.ends_with("Eye") || name.ends_with("Ear");
}

bool IsLeft(const std::string& name) { return MirrorName(name) != name && name[0] == 'L'; }

/// Lengths (m) of bone (a, b) per track frame; NaN where either joint is not estimated.
std::vector<double> BoneLengths(const TrackSamples& track, int a, int b) {
  std::vector<double> lengths;
  for (const Eigen::Matrix4Xd* joints : track.joints) {
    const bool both = Estimated(*joints, a) && Estimated(*joints, b);
    lengths.push_back(both ? (joints->col(a).head<3>() - joints->col(b).head<3>()).norm()
                           : std::numeric_limits<double>::quiet_NaN());
  }
  return lengths;
}

std::vector<double> Finite(const std::vector<double>& values) {
  std::vector<double> out;
  for (double v : values)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

std::string BoneName(const SkeletonLayout& layout, const std::pair<int, int>& bone) {
  return layout.joint_names[bone.first] + "-" + layout.joint_names[bone.second];
}

}  // namespace

std::vector<std::pair<int, int>> LayoutBones(const SkeletonLayout& layout) {
  std::vector<std::pair<int, int>> bones;
  for (int j = 0; j < layout.joint_count(); ++j)
    if (layout.parents[j] >= 0) bones.emplace_back(layout.parents[j], j);
  return bones;
}

std::vector<std::pair<int, int>> MirroredBonePairs(const SkeletonLayout& layout,
                                                   const std::vector<std::pair<int, int>>& bones) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t a = 0; a < bones.size(); ++a) {
    const std::string& pa = layout.joint_names[bones[a].first];
    const std::string& ca = layout.joint_names[bones[a].second];
    if (!IsLeft(pa) && !IsLeft(ca)) continue;  // list each pair once, from its left bone
    for (std::size_t b = 0; b < bones.size(); ++b) {
      const std::string& pb = layout.joint_names[bones[b].first];
      const std::string& cb = layout.joint_names[bones[b].second];
      const bool mirrors = (MirrorName(pa) == pb && MirrorName(ca) == cb) || (MirrorName(pa) == cb && MirrorName(ca) == pb);
      if (b != a && mirrors) pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
  return pairs;
}

std::vector<BoneStats> MeasureBones(const SkeletonLayout& layout, const TrackSamples& track) {
  std::vector<BoneStats> out;
  for (const auto& bone : LayoutBones(layout)) {
    const std::vector<double> lengths = Finite(BoneLengths(track, bone.first, bone.second));
    BoneStats s;
    s.name = BoneName(layout, bone);
    s.parent = bone.first;
    s.child = bone.second;
    s.samples = lengths.size();
    s.mean_m = Mean(lengths);
    s.std_m = StandardDeviation(lengths);
    s.cv = s.mean_m > 0.0 ? s.std_m / s.mean_m : std::numeric_limits<double>::quiet_NaN();
    s.face = IsFaceKeypoint(layout.joint_names[bone.first]) || IsFaceKeypoint(layout.joint_names[bone.second]);
    out.push_back(s);
  }
  return out;
}

std::vector<SymmetryStats> MeasureSymmetry(const SkeletonLayout& layout, const TrackSamples& track) {
  const std::vector<std::pair<int, int>> bones = LayoutBones(layout);
  std::vector<SymmetryStats> out;
  for (const auto& [l, r] : MirroredBonePairs(layout, bones)) {
    const std::vector<double> left = BoneLengths(track, bones[l].first, bones[l].second);
    const std::vector<double> right = BoneLengths(track, bones[r].first, bones[r].second);
    std::vector<double> asymmetry;
    for (std::size_t f = 0; f < left.size(); ++f) {
      const double mean = 0.5 * (left[f] + right[f]);
      if (std::isfinite(mean) && mean > 0.0) asymmetry.push_back(std::abs(left[f] - right[f]) / mean);
    }
    SymmetryStats s;
    s.left = BoneName(layout, bones[l]);
    s.right = BoneName(layout, bones[r]);
    s.samples = asymmetry.size();
    s.asymmetry = Median(asymmetry);
    out.push_back(s);
  }
  return out;
}

}  // namespace tcap::quality
