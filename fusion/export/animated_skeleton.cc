#include "fusion/export/animated_skeleton.h"

#include <algorithm>
#include <stdexcept>

namespace tcap::exporter {

int AnimatedSkeleton::CountFrames(PoseSource source) const {
  return static_cast<int>(
      std::count_if(frames.begin(), frames.end(), [source](const SkeletonPose& p) { return p.source == source; }));
}

void CheckAnimatedSkeleton(const AnimatedSkeleton& s) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("animation of person " + std::to_string(s.person_id) + ": " + what);
  };
  if (!(s.fps > 0)) fail("fps must be > 0, found " + std::to_string(s.fps));
  if (s.joints.empty()) fail("no joints");
  if (s.frames.empty()) fail("no frames");
  for (int j = 0; j < s.joint_count(); ++j) {
    const int p = s.joints[j].parent;
    if ((j == 0) != (p < 0) || p >= j) fail("joint " + s.joints[j].name + ": joint 0 must be the only root, parents first");
  }
  for (int f = 0; f < s.frame_count(); ++f)
    if (s.frames[f].world_from_joint.size() != s.joints.size())
      fail("frame " + std::to_string(s.first_frame + f) + ": " + std::to_string(s.frames[f].world_from_joint.size()) +
           " joint transforms for " + std::to_string(s.joints.size()) + " joints");
}

}  // namespace tcap::exporter
