#pragma once
/// @file Small builders shared by the fusion unit tests (Unit* suites): a camera rig, a
/// posed BODY_25 body, and hand-made detections whose candidates and PAFs are known.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "synthetic/body.h"
#include "synthetic/rig.h"

namespace tcap::unit {

// BODY_25 joints used by name in the tests.
inline constexpr int kNose = 0, kNeck = 1, kRShoulder = 2, kRElbow = 3, kRWrist = 4, kMidHip = 8;

inline std::vector<Camera> Rig(int cameras) {
  CircularRigOptions o;
  o.camera_count = cameras;
  return MakeCircularRig(o);
}

/// A standing BODY_25 person (1.75 m) whose MidHip is above the floor point (x, y).
inline Eigen::Matrix3Xd Person(double x, double y, double heading = 0.0) {
  BodyState s;
  s.position = Eigen::Vector2d(x, y);
  s.heading = heading;
  return PoseBody25(1.75, s);
}

inline Eigen::Vector2d ProjectOrDie(const Camera& camera, const Eigen::Vector3d& X) {
  Eigen::Vector2d px;
  EXPECT_TRUE(camera.Project(X, &px)) << "point behind camera " << camera.name();
  return px;
}

/// One view's detections built candidate by candidate; every candidate remembers the
/// person it belongs to (-1 for clutter) so PAFs can be generated from ownership.
class ViewBuilder {
 public:
  explicit ViewBuilder(const SkeletonLayout& layout)
      : layout_(layout), det_(ViewDetections::Empty(layout.joint_count(), layout.limb_count())),
        owner_(layout.joint_count()) {}

  /// Adds a candidate and returns its index among the joint's candidates.
  int Add(int joint, const Eigen::Vector2d& pixel, int owner, double score = 1.0) {
    det_.candidates[joint].push_back({pixel, score, {}});
    owner_[joint].push_back(owner);
    return static_cast<int>(det_.candidates[joint].size()) - 1;
  }

  /// Fills every PAF matrix with paf(limb, owner of the A candidate, owner of the B candidate).
  ViewDetections Build(const std::function<double(int, int, int)>& paf) const {
    ViewDetections d = det_;
    for (int k = 0; k < layout_.limb_count(); ++k) {
      const auto [a, b] = layout_.limbs[k];
      Eigen::MatrixXd m(owner_[a].size(), owner_[b].size());
      for (int r = 0; r < m.rows(); ++r)
        for (int c = 0; c < m.cols(); ++c) m(r, c) = paf(k, owner_[a][r], owner_[b][c]);
      d.pafs[k] = m;
    }
    return d;
  }

 private:
  const SkeletonLayout& layout_;
  ViewDetections det_;
  std::vector<std::vector<int>> owner_;
};

/// PAF `same` between candidates of one person and `cross` otherwise (clutter gets `cross`).
inline std::function<double(int, int, int)> OwnerPaf(double same, double cross) {
  return [same, cross](int, int a, int b) { return a >= 0 && a == b ? same : cross; };
}

/// Exact projections of `people` into every camera. index[v][k][j] is the candidate index
/// of person k's joint j in view v. In odd views the people are added in reverse order,
/// so candidate indices never simply equal person indices.
struct ProjectedFrame {
  FrameDetections frame;
  std::vector<std::vector<std::vector<int>>> index;
};

inline ProjectedFrame ProjectPeople(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                                    const std::vector<Eigen::Matrix3Xd>& people,
                                    const std::function<double(int, int, int)>& paf) {
  ProjectedFrame out;
  const int n = static_cast<int>(people.size());
  for (size_t v = 0; v < cameras.size(); ++v) {
    ViewBuilder builder(layout);
    std::vector<std::vector<int>> index(n, std::vector<int>(layout.joint_count(), -1));
    for (int i = 0; i < n; ++i) {
      const int k = v % 2 == 0 ? i : n - 1 - i;
      for (int j = 0; j < layout.joint_count(); ++j)
        index[k][j] = builder.Add(j, ProjectOrDie(cameras[v], people[k].col(j)), k);
    }
    out.frame.push_back(builder.Build(paf));
    out.index.push_back(std::move(index));
  }
  return out;
}

/// Runs `f`, expects std::invalid_argument, and returns its message ("" if none was thrown).
template <typename F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (...) {
    ADD_FAILURE() << "threw something other than std::invalid_argument";
    return "";
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

/// One person seen by a four-camera rig: the truth, the layout's kinematic order, and a
/// candidate choice of candidate 0 for every joint in every view (the fixture of the
/// per-person checks of tracked joints).
struct OnePersonScene {
  static constexpr int kViews = 4;
  std::vector<Camera> cameras = Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  Eigen::Matrix3Xd X = Person(0.2, 0.1, 0.4);  ///< the truth
  std::vector<int> order = KinematicOrder(layout);
  std::vector<std::vector<int>> choice =
      std::vector<std::vector<int>>(kViews, std::vector<int>(layout.joint_count(), 0));

  /// Detections at the exact projections of `detected` (one candidate per joint and view).
  FrameDetections Project(const Eigen::Matrix3Xd& detected) const {
    return ProjectPeople(cameras, layout, {detected}, OwnerPaf(1.0, 0.0)).frame;
  }
};

}  // namespace tcap::unit
