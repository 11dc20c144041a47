#include "fusion/viewer/viewer_frame.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace tcap::viewer {
namespace {

using nlohmann::json;

/// 0.1 mm: below any capture error, and short decimals keep the frames small.
double Round(double metres) { return std::round(metres * 1e4) / 1e4; }

json Point(const Eigen::Vector3d& p) { return json::array({Round(p.x()), Round(p.y()), Round(p.z())}); }

json Points(const Eigen::Matrix3Xd& points) {
  json out = json::array();
  for (Eigen::Index i = 0; i < points.cols(); ++i) out.push_back(Point(points.col(i)));
  return out;
}

json Keypoints(const Eigen::Matrix4Xd& keypoints) {
  json out = json::array();
  for (Eigen::Index i = 0; i < keypoints.cols(); ++i) {
    const Eigen::Vector4d k = keypoints.col(i);
    // JSON has no NaN: a point not estimated is sent at the origin with confidence 0.
    const bool valid = k.allFinite() && k.w() > 0;
    out.push_back(valid ? json::array({Round(k.x()), Round(k.y()), Round(k.z()), Round(k.w())})
                        : json::array({0, 0, 0, 0}));
  }
  return out;
}

Eigen::Matrix4Xd FitKeypoints(const FittedPerson& fit) {
  Eigen::Matrix4Xd out(4, static_cast<Eigen::Index>(fit.keypoints.size()));
  for (size_t k = 0; k < fit.keypoints.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = fit.keypoints[k];
  return out;
}

/// The posed mesh of `fit` without the model's marker vertices (no face uses them).
Eigen::Matrix3Xd MeshVertices(const BodyModel& model, const FittedPerson& fit) {
  const Eigen::Matrix3Xi& faces = model.data().faces;
  if (faces.size() == 0) return {};
  const Eigen::Matrix3Xd vertices = model.Pose(fit.params).vertices;
  return vertices.leftCols(faces.maxCoeff() + 1);
}

}  // namespace

ViewerCamera CameraFrustum(const Camera& camera, double depth) {
  if (!(depth > 0)) throw std::invalid_argument("CameraFrustum: depth must be > 0");
  ViewerCamera out;
  out.name = camera.name();
  out.center = camera.center();
  const Eigen::Matrix3d K_inv = camera.K().inverse();
  const double w = camera.width(), h = camera.height();
  const Eigen::Vector2d pixels[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d ray = K_inv * pixels[c].homogeneous();
    const Eigen::Vector3d point_in_cam = ray * (depth / ray.z());
    out.corners[c] = camera.R().transpose() * (point_in_cam - camera.t());
  }
  return out;
}

std::vector<ViewerPerson> ViewerPeople(const std::vector<Skeleton3D>& skeletons,
                                       const std::vector<FittedPerson>& fits, const BodyModel& model) {
  std::map<int, ViewerPerson> people;
  for (const Skeleton3D& s : skeletons) people[s.id] = {s.id, s.joints, {}};
  for (const FittedPerson& fit : fits) {
    auto [it, added] = people.try_emplace(fit.id, ViewerPerson{fit.id, {}, {}});
    if (static_cast<Eigen::Index>(fit.keypoints.size()) > it->second.keypoints.cols())
      it->second.keypoints = FitKeypoints(fit);
    it->second.vertices = MeshVertices(model, fit);
  }
  std::vector<ViewerPerson> out;
  for (auto& [id, person] : people) out.push_back(std::move(person));
  return out;
}

std::string SceneJson(const std::vector<ViewerCamera>& cameras, const Eigen::Matrix3Xi& faces, int first_frame,
                      int frame_count, double fps) {
  json cams = json::array();
  for (const ViewerCamera& c : cameras) {
    json corners = json::array();
    for (const Eigen::Vector3d& corner : c.corners) corners.push_back(Point(corner));
    cams.push_back({{"name", c.name}, {"center", Point(c.center)}, {"corners", std::move(corners)}});
  }
  json tris = json::array();
  for (Eigen::Index f = 0; f < faces.cols(); ++f) tris.push_back({faces(0, f), faces(1, f), faces(2, f)});
  return json{{"type", "scene"}, {"cameras", std::move(cams)}, {"faces", std::move(tris)},
              {"first_frame", first_frame}, {"frames", frame_count}, {"fps", fps}}
      .dump();
}

std::string FrameJson(int frame, const std::vector<ViewerPerson>& people, const std::vector<ViewerNode>& nodes) {
  json persons = json::array();
  for (const ViewerPerson& p : people)
    persons.push_back({{"id", p.id}, {"keypoints", Keypoints(p.keypoints)}, {"vertices", Points(p.vertices)}});
  json node_list = json::array();
  for (const ViewerNode& n : nodes)
    node_list.push_back({{"name", n.name}, {"latency_ms", Round(n.latency_ms)}, {"fps", Round(n.fps)}});
  return json{{"type", "frame"}, {"frame", frame}, {"people", std::move(persons)}, {"nodes", std::move(node_list)}}
      .dump();
}

}  // namespace tcap::viewer
