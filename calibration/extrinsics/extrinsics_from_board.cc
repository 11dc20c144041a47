#include "calibration/extrinsics/extrinsics_from_board.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>
#include <utility>

#include "calibration/extrinsics/person_matching.h"
#include "calibration/extrinsics/pose_graph.h"
#include "calibration/extrinsics/rig_bundle_adjustment.h"
#include "calibration/extrinsics/rig_comparison.h"

namespace tcap {
namespace {

using CameraPoses = std::vector<std::vector<std::optional<RigidTransform>>>;

/// cam_from_board of one view by planar PnP, and its reprojection RMS (pixels).
std::pair<RigidTransform, double> ViewPose(const Camera& camera, const BoardView& view, const BoardSpec& board) {
  const std::vector<cv::Point3f> object = view.ObjectPoints(board);
  cv::Mat K, dist(camera.distortion(), true), rvec, tvec;
  cv::eigen2cv(camera.K(), K);
  cv::solvePnP(object, view.corners, K, dist, rvec, tvec, false, cv::SOLVEPNP_IPPE);
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, K, dist, projected);
  double sum = 0;
  for (size_t i = 0; i < projected.size(); ++i) sum += std::pow(cv::norm(projected[i] - view.corners[i]), 2);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  RigidTransform pose;
  cv::cv2eigen(R, pose.R);
  cv::cv2eigen(tvec, pose.t);
  return {pose, std::sqrt(sum / projected.size())};
}

/// Every view's cam_from_board (nullopt: not seen, or left out for its RMS); counts per camera.
CameraPoses BoardPoses(const std::vector<Camera>& intrinsics, const std::vector<BoardCapture>& captures,
                       const BoardSpec& board, const BoardExtrinsicsOptions& options, BoardExtrinsics* result) {
  const size_t n = intrinsics.size();
  result->views.assign(n, 0);
  result->rejected_views.assign(n, 0);
  CameraPoses poses(captures.size(), std::vector<std::optional<RigidTransform>>(n));
  for (size_t k = 0; k < captures.size(); ++k) {
    if (captures[k].size() != n)
      throw std::invalid_argument(fmt::format("capture {} has {} views for {} cameras", k, captures[k].size(), n));
    for (size_t c = 0; c < n; ++c) {
      if (!captures[k][c]) continue;
      const auto [pose, rms] = ViewPose(intrinsics[c], *captures[k][c], board);
      if (rms > options.max_view_rms_px) {
        ++result->rejected_views[c];
        continue;
      }
      poses[k][c] = pose;
      ++result->views[c];
    }
  }
  return poses;
}

/// The chained cameras; throws naming those the board never linked to the others.
PoseGraph ChainCameras(const std::vector<Camera>& intrinsics, const CameraPoses& poses,
                       const BoardExtrinsicsOptions& options, const BoardExtrinsics& counts) {
  const int reference =
      static_cast<int>(std::max_element(counts.views.begin(), counts.views.end()) - counts.views.begin());
  PoseGraphOptions graph_options;
  graph_options.max_rotation_deg = options.max_rotation_deg;
  graph_options.max_translation_m = options.max_translation_m;
  const PoseGraph graph = ChainCameraPoses(poses, reference, graph_options);
  std::string missing;
  for (size_t c = 0; c < intrinsics.size(); ++c)
    if (!graph.cam_from_reference[c])
      missing += fmt::format("{}\"{}\" ({} board views)", missing.empty() ? "" : ", ", intrinsics[c].name(),
                             counts.views[c]);
  if (!missing.empty())
    throw std::invalid_argument(
        "camera " + missing +
        " never saw the board in the same capture as the posed cameras (or those captures disagree): film the board "
        "where each of them and a neighbour both see it whole enough, at the same instants");
  return graph;
}

/// The captures two or more posed cameras saw as rigid objects of the bundle (placed by
/// their first view), each view's corners as rigid points; observations in undistorted
/// normalised coordinates. *objects gets each object's capture.
RigBundle MakeBundle(const std::vector<Camera>& intrinsics, const std::vector<BoardCapture>& captures,
                     const CameraPoses& poses, const PoseGraph& graph, const BoardSpec& board,
                     std::vector<int>* objects) {
  RigBundle bundle;
  for (const auto& pose : graph.cam_from_reference) {
    bundle.rotations.push_back(pose->R);
    bundle.translations.push_back(pose->t);
  }
  const std::vector<cv::Point3f> object = board.ObjectPoints();
  for (size_t k = 0; k < captures.size(); ++k) {
    std::vector<int> seen;
    for (size_t c = 0; c < intrinsics.size(); ++c)
      if (poses[k][c]) seen.push_back(static_cast<int>(c));
    if (seen.size() < 2) continue;
    const RigidTransform reference_from_board = graph.cam_from_reference[seen[0]]->Inverse() * *poses[k][seen[0]];
    const int index = static_cast<int>(objects->size());
    objects->push_back(static_cast<int>(k));
    bundle.object_rotations.push_back(reference_from_board.R);
    bundle.object_translations.push_back(reference_from_board.t);
    std::vector<int> point_of(object.size(), -1);  // a corner seen by several cameras is one point
    for (const int c : seen) {
      const BoardView& view = *captures[k][c];
      const Camera& camera = intrinsics[c];
      for (size_t i = 0; i < view.ids.size(); ++i) {
        int& point = point_of[view.ids[i]];
        if (point < 0) {
          const cv::Point3f& p = object[view.ids[i]];
          const Eigen::Vector3d local(p.x, p.y, p.z);
          point = static_cast<int>(bundle.points.size());
          bundle.points.push_back(reference_from_board * local);
          bundle.rigid.push_back(RigidPoint{index, local});
        }
        const Eigen::Vector2d pixel(view.corners[i].x, view.corners[i].y);
        bundle.observations.push_back({c, point,
                                       NormalizedImagePoint(camera, pixel),
                                       Eigen::Vector2d(camera.K()(0, 0), camera.K()(1, 1))});
      }
    }
  }
  return bundle;
}

/// Drops the observations over `reject_px`, counted per camera in *rejected.
void RejectOutliers(const std::vector<double>& errors, double reject_px, RigBundle* bundle,
                    std::vector<int>* rejected) {
  std::vector<BundleObservation> kept;
  for (size_t i = 0; i < errors.size(); ++i)
    if (errors[i] <= reject_px) kept.push_back(bundle->observations[i]);
    else ++(*rejected)[bundle->observations[i].camera];
  bundle->observations = std::move(kept);
}

/// The rig moved from the reference camera's frame into the world of the board `object`.
std::vector<Camera> BoardWorld(const std::vector<Camera>& intrinsics, const RigBundle& bundle, int object) {
  std::vector<Camera> rig;
  for (size_t c = 0; c < intrinsics.size(); ++c) {
    Eigen::Matrix<double, 3, 4> cam_from_reference;
    cam_from_reference << bundle.rotations[c], bundle.translations[c];
    const Camera& in = intrinsics[c];
    rig.emplace_back(in.name(), in.K(), cam_from_reference, in.width(), in.height(), in.distortion());
  }
  const RigidTransform reference_from_board{bundle.object_rotations[object], bundle.object_translations[object]};
  // The board's own z points into its printed face; the world's z comes out of it.
  const RigidTransform world_from_board{Eigen::Vector3d(1, -1, -1).asDiagonal(), Eigen::Vector3d::Zero()};
  const RigidTransform world_from_reference = world_from_board * reference_from_board.Inverse();
  return MoveRig(rig, 1.0, world_from_reference.R, world_from_reference.t);
}

}  // namespace

void BoardExtrinsicsOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("BoardExtrinsicsOptions: ") + what);
  };
  require(max_view_rms_px > 0, "max_view_rms_px must be > 0");
  require(max_rotation_deg > 0 && max_translation_m > 0, "max_rotation_deg and max_translation_m must be > 0");
  require(loss_px > 0 && reject_px > 0, "loss_px and reject_px must be > 0");
}

BoardExtrinsics CalibrateExtrinsicsFromBoard(const std::vector<Camera>& intrinsics,
                                             const std::vector<BoardCapture>& captures, const BoardSpec& board,
                                             const BoardExtrinsicsOptions& options) {
  options.Validate();
  if (intrinsics.size() < 2) throw std::invalid_argument("board extrinsics need 2 or more cameras");
  BoardExtrinsics result;
  const CameraPoses poses = BoardPoses(intrinsics, captures, board, options, &result);
  const PoseGraph graph = ChainCameras(intrinsics, poses, options, result);
  result.parent = graph.parent;
  result.support = graph.support;
  for (const auto& capture : poses)
    result.captures += std::count_if(capture.begin(), capture.end(), [](const auto& p) { return p.has_value(); }) >= 2;
  std::vector<int> objects;
  RigBundle bundle = MakeBundle(intrinsics, captures, poses, graph, board, &objects);
  BundleOptions bundle_options;
  bundle_options.loss_px = options.loss_px;
  bundle_options.refine_focal = options.refine_focal;
  // The gauge: the reference camera stays put; the boards' known size gives the scale.
  bundle_options.fixed_camera = std::find(graph.parent.begin(), graph.parent.end(), -1) - graph.parent.begin();
  result.rejected.assign(intrinsics.size(), 0);
  RejectOutliers(AdjustBundle(&bundle, bundle_options), options.reject_px, &bundle, &result.rejected);
  const std::vector<double> errors = AdjustBundle(&bundle, bundle_options);
  PerCameraReprojection(bundle, errors, &result.rms_px, &result.observations);
  result.world_capture = objects.front();
  result.cameras = BoardWorld(WithFocalScales(intrinsics, bundle), bundle, 0);
  return result;
}

}  // namespace tcap
