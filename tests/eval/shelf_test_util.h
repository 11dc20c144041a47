#pragma once
// Test helpers: a hand-built standing SHELF15 person and its exact BODY_25 counterpart.

#include <Eigen/Core>

#include "eval/shelf_gt_io.h"
#include "common/skeleton/detections.h"

namespace tcap::testing {

// A person standing at (x, y) facing +y (so the person's right is +x), z up. The GT head is
// built so that the reference head formula (FORMAT.md 7) reproduces it exactly from
// MakeBody25FromGt: Neck = shoulder centre, ear centre = 2 * Shelf12 - shoulder centre.
inline ShelfPerson MakeStandingGt(int id, double x, double y) {
  ShelfPerson p;
  p.id = id;
  auto set = [&](int j, double dx, double dy, double z) { p.joints.col(j) = Eigen::Vector3d(x + dx, y + dy, z); };
  set(0, 0.10, 0.00, 0.08), set(1, 0.10, 0.02, 0.47), set(2, 0.10, 0.00, 0.86);      // R ankle, knee, hip
  set(3, -0.10, 0.00, 0.86), set(4, -0.10, 0.02, 0.47), set(5, -0.10, 0.00, 0.08);   // L hip, knee, ankle
  set(6, 0.24, 0.06, 0.88), set(7, 0.21, 0.00, 1.13), set(8, 0.18, 0.00, 1.40);      // R wrist, elbow, shoulder
  set(9, -0.18, 0.00, 1.40), set(10, -0.21, 0.00, 1.13), set(11, -0.24, 0.06, 0.88); // L shoulder, elbow, wrist
  set(12, 0.0, 0.0, 1.50);
  // faceDir of the BODY_25 copy is +y: (Neck - MidHip) x (RShoulder - LShoulder) = z x x.
  p.joints.col(13) = p.joints.col(12) + Eigen::Vector3d(0.0, 0.125, 0.145);
  p.joints.col(14) = 0.5 * (p.joints.col(2) + p.joints.col(3));
  return p;
}

// A BODY_25 skeleton (25 joints, confidence 1) whose FORMAT.md 7 conversion is `gt`.
inline Skeleton3D MakeBody25FromGt(const ShelfPerson& gt, int id) {
  Skeleton3D s;
  s.id = id;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  auto put = [&](int b, const Eigen::Vector3d& v) { s.joints.col(b) << v, 1.0; };
  const auto& g = gt.joints;
  const int from_shelf[15][2] = {{11, 0}, {10, 1}, {9, 2}, {12, 3}, {13, 4}, {14, 5}, {4, 6}, {3, 7},
                                 {2, 8},  {5, 9},  {6, 10}, {7, 11}, {8, 14}, {-1, -1}, {-1, -1}};
  for (const auto& m : from_shelf)
    if (m[0] >= 0) put(m[0], g.col(m[1]));
  const Eigen::Vector3d shoulders = 0.5 * (g.col(8) + g.col(9));
  put(1, shoulders);  // Neck
  const Eigen::Vector3d ears = 2.0 * g.col(12) - shoulders;
  const Eigen::Vector3d left = (g.col(9) - g.col(8)).normalized();
  const Eigen::Vector3d fwd = (g.col(13) - g.col(12) - 0.145 * Eigen::Vector3d::UnitZ()).normalized();
  put(17, ears - 0.075 * left), put(18, ears + 0.075 * left);                  // REar, LEar
  put(0, ears + 0.10 * fwd - 0.03 * Eigen::Vector3d::UnitZ());                 // Nose
  put(15, ears + 0.08 * fwd - 0.03 * left), put(16, ears + 0.08 * fwd + 0.03 * left);  // REye, LEye
  for (int b = 19; b < 25; ++b) put(b, g.col(b <= 21 ? 5 : 0));  // feet at the ankles
  return s;
}

}  // namespace tcap::testing
