#include "calibration/extrinsics/extrinsics_from_people.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <optional>
#include <stdexcept>

#include "calibration/extrinsics/person_matching.h"
#include "calibration/extrinsics/rig_bundle_adjustment.h"
#include "calibration/extrinsics/rig_comparison.h"
#include "calibration/extrinsics/world_frame.h"
#include "common/geometry/triangulation.h"
#include "common/skeleton/body25.h"
#include "fusion/association/four_d_associator.h"

namespace tcap {
namespace {

/// cam_from_world of a posed camera.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// The reconstruction as it grows: poses of the cameras placed so far, a point per track.
struct Reconstruction {
  std::vector<std::optional<Pose>> poses;
  std::vector<std::optional<Eigen::Vector3d>> points;  ///< per track
};

Camera WithPose(const Camera& c, const Pose& p) {
  Eigen::Matrix<double, 3, 4> Rt;
  Rt << p.R, p.t;
  return Camera(c.name(), c.K(), Rt, c.width(), c.height(), c.distortion());
}

/// The tracks' entries of two cameras, index pairs into track.pixels.
struct SharedTrack {
  int track, in_a, in_b;
};

std::vector<SharedTrack> Shared(const std::vector<KeypointTrack>& tracks, int a, int b) {
  std::vector<SharedTrack> shared;
  for (size_t t = 0; t < tracks.size(); ++t) {
    const auto& cams = tracks[t].cameras;
    const auto ia = std::find(cams.begin(), cams.end(), a), ib = std::find(cams.begin(), cams.end(), b);
    if (ia != cams.end() && ib != cams.end())
      shared.push_back({static_cast<int>(t), static_cast<int>(ia - cams.begin()), static_cast<int>(ib - cams.begin())});
  }
  return shared;
}

/// Relative pose of b from a's frame (b_from_a, unit baseline) by the five-point RANSAC.
Pose RelativePose(const std::vector<Camera>& cams, const std::vector<KeypointTrack>& tracks,
                  const std::vector<SharedTrack>& shared, int a, int b, double ransac_px) {
  std::vector<cv::Point2d> pa, pb;
  for (const SharedTrack& s : shared) {
    const Eigen::Vector2d na = NormalizedImagePoint(cams[a], tracks[s.track].pixels[s.in_a]);
    const Eigen::Vector2d nb = NormalizedImagePoint(cams[b], tracks[s.track].pixels[s.in_b]);
    pa.emplace_back(na.x(), na.y());
    pb.emplace_back(nb.x(), nb.y());
  }
  const double focal = 0.5 * (cams[a].K()(0, 0) + cams[b].K()(0, 0));
  cv::Mat mask, R, t;
  const cv::Mat E = cv::findEssentialMat(pa, pb, cv::Mat::eye(3, 3, CV_64F), cv::RANSAC, 0.999, ransac_px / focal, mask);
  if (E.empty() || E.rows != 3)
    throw std::invalid_argument(fmt::format("cameras \"{}\" and \"{}\": no essential matrix from {} shared keypoints",
                                            cams[a].name(), cams[b].name(), shared.size()));
  cv::recoverPose(E, pa, pb, cv::Mat::eye(3, 3, CV_64F), R, t, mask);
  Pose p;
  cv::cv2eigen(R, p.R);
  cv::cv2eigen(t, p.t);
  return p;
}

/// The pair of cameras sharing the most keypoints.
std::pair<int, int> InitialPair(const std::vector<KeypointTrack>& tracks, int n, int min_shared) {
  std::pair<int, int> best{-1, -1};
  size_t most = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const size_t count = Shared(tracks, a, b).size();
      if (count > most) most = count, best = {a, b};
    }
  if (best.first < 0 || static_cast<int>(most) < min_shared)
    throw std::invalid_argument(fmt::format(
        "no two cameras share {} matched keypoints (best: {}): film people seen by several cameras at once, and "
        "check the detections and that the recording is synchronised",
        min_shared, most));
  return best;
}

/// Triangulates every track seen by two or more posed cameras (robustly).
void TriangulateTracks(const std::vector<Camera>& intrinsics, const std::vector<KeypointTrack>& tracks,
                       double ransac_px, Reconstruction* r) {
  std::vector<Camera> posed;
  std::vector<int> index(intrinsics.size(), -1);
  for (size_t c = 0; c < intrinsics.size(); ++c)
    if (r->poses[c]) index[c] = static_cast<int>(posed.size()), posed.push_back(WithPose(intrinsics[c], *r->poses[c]));
  TriangulationOptions options;
  options.outlier_threshold_px = 2 * ransac_px;
  r->points.assign(tracks.size(), std::nullopt);
  for (size_t t = 0; t < tracks.size(); ++t) {
    std::vector<ViewObservation> obs;
    for (size_t k = 0; k < tracks[t].cameras.size(); ++k)
      if (index[tracks[t].cameras[k]] >= 0) obs.push_back({index[tracks[t].cameras[k]], tracks[t].pixels[k], 1.0});
    if (obs.size() < 2) continue;
    const TriangulatedPoint p = Triangulate(posed, obs, options);
    if (p.valid) r->points[t] = p.position;
  }
}

/// Poses camera c by PnP RANSAC against the triangulated tracks it sees; false with fewer
/// than min_shared such tracks or too few inliers.
bool RegisterCamera(const Camera& camera, int c, const std::vector<KeypointTrack>& tracks,
                    const PeopleExtrinsicsOptions& options, Reconstruction* r) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (!r->points[t]) continue;
    const auto& cams = tracks[t].cameras;
    const auto it = std::find(cams.begin(), cams.end(), c);
    if (it == cams.end()) continue;
    const Eigen::Vector2d n = NormalizedImagePoint(camera, tracks[t].pixels[it - cams.begin()]);
    object.emplace_back(r->points[t]->x(), r->points[t]->y(), r->points[t]->z());
    image.emplace_back(n.x(), n.y());
  }
  if (static_cast<int>(object.size()) < options.min_shared) return false;
  cv::Mat rvec, tvec, inliers;
  const bool ok = cv::solvePnPRansac(object, image, cv::Mat::eye(3, 3, CV_64F), cv::Mat(), rvec, tvec, false, 1000,
                                     options.ransac_px / camera.K()(0, 0), 0.999, inliers, cv::SOLVEPNP_EPNP);
  if (!ok || inliers.rows < options.min_shared / 2) return false;
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Pose p;
  cv::cv2eigen(R, p.R);
  cv::cv2eigen(tvec, p.t);
  r->poses[c] = p;
  return true;
}

/// The bundle of the posed cameras and triangulated tracks; `point_track[i]` is the track
/// of bundle point i. Observations listed in `dropped` (track, camera) are left out.
RigBundle MakeBundle(const std::vector<Camera>& intrinsics, const std::vector<KeypointTrack>& tracks,
                     const Reconstruction& r, const std::vector<std::vector<bool>>& dropped,
                     std::vector<int>* point_track) {
  RigBundle b;
  for (const auto& pose : r.poses) {
    b.rotations.push_back(pose ? pose->R : Eigen::Matrix3d::Identity());
    b.translations.push_back(pose ? pose->t : Eigen::Vector3d::Zero());
  }
  point_track->clear();
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (!r.points[t]) continue;
    const int point = static_cast<int>(b.points.size());
    int seen = 0;
    for (size_t k = 0; k < tracks[t].cameras.size(); ++k) {
      const int c = tracks[t].cameras[k];
      if (!r.poses[c] || dropped[t][k]) continue;
      const Camera& cam = intrinsics[c];
      b.observations.push_back({c, point, NormalizedImagePoint(cam, tracks[t].pixels[k]), Eigen::Vector2d(cam.K()(0, 0), cam.K()(1, 1))});
      ++seen;
    }
    if (seen < 2) {
      b.observations.resize(b.observations.size() - seen);
      continue;
    }
    b.points.push_back(*r.points[t]);
    point_track->push_back(static_cast<int>(t));
  }
  return b;
}

/// Adjusts the bundle twice: after the first pass, observations over reject_px are
/// dropped. Writes the result back into `r` (and, with refine_focal, the focal lengths into
/// *intrinsics) and fills the per-camera statistics.
void AdjustAndReject(std::vector<Camera>* intrinsics, const std::vector<KeypointTrack>& tracks,
                     std::pair<int, int> gauge, const PeopleExtrinsicsOptions& options, Reconstruction* r,
                     PeopleExtrinsics* result) {
  std::vector<std::vector<bool>> dropped(tracks.size());
  for (size_t t = 0; t < tracks.size(); ++t) dropped[t].assign(tracks[t].cameras.size(), false);
  BundleOptions bundle_options;
  bundle_options.loss_px = options.loss_px;
  bundle_options.fixed_camera = gauge.first;
  bundle_options.fixed_baseline_camera = gauge.second;
  bundle_options.refine_focal = options.refine_focal;
  std::vector<int> point_track;
  RigBundle bundle = MakeBundle(*intrinsics, tracks, *r, dropped, &point_track);
  std::vector<double> errors = AdjustBundle(&bundle, bundle_options);
  *intrinsics = WithFocalScales(*intrinsics, bundle);
  const size_t n = intrinsics->size();
  result->rejected.assign(n, 0);
  for (size_t i = 0; i < errors.size(); ++i) {
    if (errors[i] <= options.reject_px) continue;
    const BundleObservation& o = bundle.observations[i];
    const KeypointTrack& track = tracks[point_track[o.point]];
    const size_t k = std::find(track.cameras.begin(), track.cameras.end(), o.camera) - track.cameras.begin();
    dropped[point_track[o.point]][k] = true;
    ++result->rejected[o.camera];
  }
  for (size_t c = 0; c < n; ++c)
    if (r->poses[c]) r->poses[c] = Pose{bundle.rotations[c], bundle.translations[c]};
  for (size_t i = 0; i < point_track.size(); ++i) r->points[point_track[i]] = bundle.points[i];
  bundle = MakeBundle(*intrinsics, tracks, *r, dropped, &point_track);
  errors = AdjustBundle(&bundle, bundle_options);
  *intrinsics = WithFocalScales(*intrinsics, bundle);
  for (size_t c = 0; c < n; ++c)
    if (r->poses[c]) r->poses[c] = Pose{bundle.rotations[c], bundle.translations[c]};
  r->points.assign(tracks.size(), std::nullopt);
  for (size_t i = 0; i < point_track.size(); ++i) r->points[point_track[i]] = bundle.points[i];
  PerCameraReprojection(bundle, errors, &result->rms_px, &result->observations);
  result->points = static_cast<int>(bundle.points.size());
}

/// Poses every camera: the initial pair (returned in *pair: its first camera stays at the
/// origin, its second at unit distance), then the camera seeing the most triangulated
/// keypoints, one at a time; throws naming a camera that cannot be posed.
Reconstruction PoseCameras(const std::vector<Camera>& intrinsics, const std::vector<KeypointTrack>& tracks,
                           const PeopleExtrinsicsOptions& options, std::pair<int, int>* pair) {
  const int n = static_cast<int>(intrinsics.size());
  const auto [a, b] = InitialPair(tracks, n, options.min_shared);
  Reconstruction r;
  r.poses.assign(n, std::nullopt);
  r.poses[a] = Pose{};
  r.poses[b] = RelativePose(intrinsics, tracks, Shared(tracks, a, b), a, b, options.ransac_px);
  *pair = {a, b};
  TriangulateTracks(intrinsics, tracks, options.ransac_px, &r);
  for (int placed = 2; placed < n; ++placed) {
    // The unposed camera that sees the most triangulated keypoints goes next.
    int next = -1, most = -1;
    for (int c = 0; c < n; ++c) {
      if (r.poses[c]) continue;
      int seen = 0;
      for (size_t t = 0; t < tracks.size(); ++t)
        seen += r.points[t] && std::count(tracks[t].cameras.begin(), tracks[t].cameras.end(), c);
      if (seen > most) most = seen, next = c;
    }
    if (!RegisterCamera(intrinsics[next], next, tracks, options, &r))
      throw std::invalid_argument(fmt::format(
          "camera \"{}\" shares only {} keypoints with the cameras posed so far ({} needed): check that it sees the "
          "people the others see, at the same time",
          intrinsics[next].name(), most, options.min_shared));
    TriangulateTracks(intrinsics, tracks, options.ransac_px, &r);
  }
  return r;
}

/// Up, metric scale and floor from the reconstructed people (WorldFrameFromPeople): sets
/// result->cameras and result->scale.
void PlaceInWorld(const std::vector<Camera>& intrinsics, const std::vector<KeypointTrack>& tracks,
                  const Reconstruction& r, int first_camera, const PeopleExtrinsicsOptions& options,
                  PeopleExtrinsics* result) {
  std::vector<FramePoint> points;
  for (size_t t = 0; t < tracks.size(); ++t)
    if (r.points[t]) points.push_back({tracks[t].frame, tracks[t].person, tracks[t].joint, *r.points[t]});
  const Eigen::Vector3d forward = r.poses[first_camera]->R.row(2).transpose();  // its optical axis
  const WorldFrame w = WorldFrameFromPeople(points, options.person_height, forward);
  result->scale = w.scale;
  std::vector<Camera> reconstructed;
  for (size_t c = 0; c < intrinsics.size(); ++c) reconstructed.push_back(WithPose(intrinsics[c], *r.poses[c]));
  result->cameras = MoveRig(reconstructed, w.scale, w.rotation, w.translation);
}

/// Keypoint tracks from the 4D association (FourDAssociator) under a first metric rig: each
/// tracked person's joints with the 2D candidates the association gave them (score at least
/// `min_score`), so joints are paired through the people's motion, not frame by frame.
std::vector<KeypointTrack> AssociatedTracks(const std::vector<Camera>& rig,
                                            const std::vector<std::vector<ViewDetections>>& streams, double min_score) {
  FourDAssociator associator(rig, Body25Layout());
  size_t frames = streams[0].size();
  for (const auto& stream : streams) frames = std::min(frames, stream.size());
  std::vector<KeypointTrack> tracks;
  for (size_t k = 0; k < frames; ++k) {
    FrameDetections frame;
    for (const auto& stream : streams) frame.push_back(stream[k]);
    std::vector<AssociatedDetections> associated;
    associator.Process(frame, nullptr, &associated);
    for (const AssociatedDetections& person : associated)
      for (int j = 0; j < associator.layout().joint_count(); ++j) {
        KeypointTrack track{static_cast<int>(k), person.id, j, {}, {}};
        for (size_t c = 0; c < person.views.size(); ++c)
          if (person.views[c].cols() > j && person.views[c](2, j) >= min_score) {
            track.cameras.push_back(static_cast<int>(c));
            track.pixels.emplace_back(person.views[c](0, j), person.views[c](1, j));
          }
        if (track.cameras.size() >= 2) tracks.push_back(std::move(track));
      }
  }
  return tracks;
}

}  // namespace

void PeopleExtrinsicsOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("PeopleExtrinsicsOptions: ") + what);
  };
  require(min_score > 0 && min_score <= 1, "min_score must be in (0, 1]");
  require(min_shared >= 8, "min_shared must be >= 8 (the essential matrix needs them)");
  require(ransac_px > 0 && loss_px > 0 && reject_px > 0, "ransac_px, loss_px and reject_px must be > 0");
  require(person_height > 0.5 && person_height < 2.5, "person_height must be in (0.5, 2.5) metres");
}

PeopleExtrinsics CalibrateExtrinsicsFromPeople(const std::vector<Camera>& intrinsics,
                                               const std::vector<std::vector<ViewDetections>>& streams,
                                               const PeopleExtrinsicsOptions& options) {
  options.Validate();
  if (intrinsics.size() < 2) throw std::invalid_argument("calibrating extrinsics needs at least 2 cameras");
  if (streams.size() != intrinsics.size())
    throw std::invalid_argument(fmt::format("{} detection streams for {} cameras", streams.size(), intrinsics.size()));
  PersonMatchOptions match;
  match.min_score = options.min_score;
  match.inlier_px = options.ransac_px;
  const std::vector<KeypointTrack> tracks = BuildPersonTracks(intrinsics, streams, match);
  std::pair<int, int> gauge;
  Reconstruction r = PoseCameras(intrinsics, tracks, options, &gauge);
  PeopleExtrinsics result;
  std::vector<Camera> cameras = intrinsics;  // their focal lengths refined with refine_focal
  AdjustAndReject(&cameras, tracks, gauge, options, &r, &result);
  PlaceInWorld(cameras, tracks, r, gauge.first, options, &result);
  if (options.refine_with_association) {
    const std::vector<KeypointTrack> associated = AssociatedTracks(result.cameras, streams, options.min_score);
    Reconstruction world;
    for (const Camera& camera : result.cameras) world.poses.push_back(Pose{camera.R(), camera.t()});
    TriangulateTracks(cameras, associated, options.ransac_px, &world);
    const double first_scale = result.scale;
    AdjustAndReject(&cameras, associated, gauge, options, &world, &result);
    PlaceInWorld(cameras, associated, world, gauge.first, options, &result);
    result.scale *= first_scale;
  }
  return result;
}

}  // namespace tcap
