#include "fusion/export/marker_track.h"

#include <stdexcept>

#include "common/skeleton/layout.h"

namespace tcap::exporter {
namespace {

/// The layout of skeletons with `joint_count` keypoints, or nullptr.
const SkeletonLayout* LayoutWithJoints(int joint_count) {
  for (const SkeletonLayout* layout : {&Body25Layout(), &Coco17Layout(), &Shelf15Layout()})
    if (layout->joint_count() == joint_count) return layout;
  return nullptr;
}

}  // namespace

MarkerTrack MarkersOfPerson(const PersonTrack& track) {
  const std::string person = "person " + std::to_string(track.id);
  int joints = -1;
  for (const PersonFrame& frame : track.frames) {
    if (!frame.skeleton) continue;
    const int n = static_cast<int>(frame.skeleton->joints.cols());
    if (joints >= 0 && n != joints)
      throw std::invalid_argument(person + ": skeletons of " + std::to_string(joints) + " and " + std::to_string(n) +
                                  " keypoints in one run");
    joints = n;
  }
  if (joints < 0) throw std::invalid_argument(person + ": no 3D skeleton in keypoints3d/: no markers to export");
  const SkeletonLayout* layout = LayoutWithJoints(joints);
  if (!layout)
    throw std::invalid_argument(person + ": skeletons of " + std::to_string(joints) +
                                " keypoints: not BODY_25 (25), COCO-17 (17) or Shelf-15 (15)");
  MarkerTrack out;
  out.person_id = track.id;
  out.first_frame = track.first_frame;
  out.names = layout->joint_names;
  for (const PersonFrame& frame : track.frames)
    out.frames.push_back(frame.skeleton ? frame.skeleton->joints : Eigen::Matrix4Xd::Zero(4, joints));
  return out;
}

}  // namespace tcap::exporter
