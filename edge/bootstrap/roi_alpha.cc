#include "edge/bootstrap/roi_alpha.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/skeleton/body25.h"

namespace tcap {
namespace {

// BODY_25 indices.
using namespace body25;

bool Circle(const Camera& camera, const Eigen::Vector3d& centre, double radius_m, double min_px, RoiAlpha* roi) {
  if (!camera.Project(centre, &roi->centre)) return false;
  roi->centre_world = centre;
  roi->radius = camera.K()(0, 0) * radius_m / camera.Depth(centre);
  if (2 * roi->radius < min_px) return false;
  const double x0 = std::max(0.0, roi->centre.x() - roi->radius), y0 = std::max(0.0, roi->centre.y() - roi->radius);
  const double x1 = std::min<double>(camera.width(), roi->centre.x() + roi->radius);
  const double y1 = std::min<double>(camera.height(), roi->centre.y() + roi->radius);
  if (x1 - x0 < min_px / 2 || y1 - y0 < min_px / 2) return false;  // (almost) off the image
  roi->box = {x0, y0, x1 - x0, y1 - y0};
  return true;
}

}  // namespace

void BootstrapOptions::Validate() const {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("BootstrapOptions.") + field + " out of range");
  };
  require(hand_radius_m > 0 && face_radius_m > 0, "hand_radius_m / face_radius_m (must be > 0)");
  require(hand_extrapolation >= 0 && hand_extrapolation <= 1, "hand_extrapolation (0..1)");
  require(min_roi_px >= 0, "min_roi_px (>= 0)");
  require(nms_iou > 0 && nms_iou <= 1, "nms_iou (0..1]");
  require(min_body_confidence >= 0 && min_score >= 0 && fallback_min_score >= 0,
          "min_body_confidence / min_score / fallback_min_score (>= 0)");
}

std::vector<RoiAlpha> ComputeRoiAlpha(const Camera& camera, const std::vector<PersonInView>& people,
                                      const BootstrapOptions& options) {
  std::vector<RoiAlpha> rois;
  for (const PersonInView& person : people) {
    if (person.joints.cols() != 25 || person.associated.cols() != 25) {
      throw std::invalid_argument("ComputeRoiAlpha: person " + std::to_string(person.id) +
                                  " is not BODY_25 (needs 25 joints and 25 associated detections)");
    }
    const auto known = [&](int j) { return person.joints(3, j) >= options.min_body_confidence; };
    const auto at = [&](int j) -> Eigen::Vector3d { return person.joints.col(j).head<3>(); };
    for (const BodyPart side : {BodyPart::kLeftHand, BodyPart::kRightHand}) {
      const int wrist = side == BodyPart::kLeftHand ? kLWrist : kRWrist;
      const int elbow = side == BodyPart::kLeftHand ? kLElbow : kRElbow;
      if (!known(wrist) || !known(elbow) || !(person.associated(2, wrist) > 0)) continue;
      RoiAlpha roi;
      roi.person_id = person.id;
      roi.part = side;
      roi.body_anchor = person.associated.col(wrist).head<2>();
      roi.wrist_world = at(wrist);
      const Eigen::Vector3d centre = at(wrist) + options.hand_extrapolation * (at(wrist) - at(elbow));
      if (Circle(camera, centre, options.hand_radius_m, options.min_roi_px, &roi)) rois.push_back(roi);
    }
    Eigen::Vector3d head = Eigen::Vector3d::Zero();
    int head_count = 0;
    bool associated = false;
    for (int j : kHeadJoints) {
      if (!known(j)) continue;
      head += at(j);
      ++head_count;
      associated = associated || person.associated(2, j) > 0;
    }
    if (head_count == 0 || !associated) continue;
    RoiAlpha roi;
    roi.person_id = person.id;
    roi.part = BodyPart::kFace;
    roi.body_anchor = person.associated(2, kNose) > 0 ? Eigen::Vector2d(person.associated.col(kNose).head<2>())
                                                       : Eigen::Vector2d(-1e9, -1e9);
    if (Circle(camera, head / head_count, options.face_radius_m, options.min_roi_px, &roi)) rois.push_back(roi);
  }
  return rois;
}

}  // namespace tcap
