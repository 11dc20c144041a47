#pragma once
/// @file Builders shared by the quality report tests: a three-camera rig, a standing
/// BODY_25 person as a Skeleton3D, and detections made by projecting people with a known
/// pixel offset per camera.

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "synthetic/body.h"
#include "synthetic/rig.h"

namespace tcap::quality::testing {

/// Three cameras on a 4 m circle looking at the rig centre (1032 x 776, f = 1000 px).
inline std::vector<Camera> Rig3() {
  CircularRigOptions o;
  o.camera_count = 3;
  return MakeCircularRig(o);
}

/// A standing 1.75 m person whose MidHip is above (x, y), every joint confidence 1.
inline Skeleton3D StandingPerson(int id, double x = 0.0, double y = 0.0) {
  BodyState state;
  state.position = Eigen::Vector2d(x, y);
  const Eigen::Matrix3Xd joints = PoseBody25(1.75, state);
  Skeleton3D s;
  s.id = id;
  s.joints.resize(4, joints.cols());
  s.joints.topRows<3>() = joints;
  s.joints.row(3).setOnes();
  return s;
}

/// Zero PAF matrices shaped for the candidates of `view` (the report ignores PAFs).
inline void ShapePafs(const SkeletonLayout& layout, ViewDetections* view) {
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    view->pafs[k] = Eigen::MatrixXd::Zero(view->candidates[a].size(), view->candidates[b].size());
  }
}

/// Detections of every camera: each person's every joint projected and moved by
/// `offsets[camera]` pixels (one candidate per person and joint, score 1).
inline FrameDetections ProjectedDetections(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                                           const std::vector<Skeleton3D>& people,
                                           const std::vector<Eigen::Vector2d>& offsets) {
  FrameDetections frame;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    ViewDetections view = ViewDetections::Empty(layout.joint_count(), layout.limb_count());
    for (const Skeleton3D& person : people)
      for (int j = 0; j < layout.joint_count(); ++j) {
        Eigen::Vector2d pixel;
        if (cameras[c].Project(person.joints.col(j).head<3>(), &pixel))
          view.candidates[j].push_back({pixel + offsets[c], 1.0, {}});
      }
    ShapePafs(layout, &view);
    frame.push_back(view);
  }
  return frame;
}

}  // namespace tcap::quality::testing
