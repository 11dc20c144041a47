#include "fusion/feedback/render_occupancy.h"

namespace tcap {

std::vector<OccupancyMap> RenderOccupancy(const BodyModel& model, const std::vector<Camera>& cameras,
                                          const std::vector<FittedBody>& bodies, const OccupancyOptions& options) {
  std::vector<PosedBody> posed;
  posed.reserve(bodies.size());  // no reallocation: the meshes point into it
  std::vector<OccupantMesh> meshes;
  for (const FittedBody& body : bodies) {
    posed.push_back(model.Pose(body.params, true));
    meshes.push_back({body.id, &posed.back().vertices, &model.data().faces, model.data().closed_mesh});
  }
  std::vector<OccupancyMap> maps;
  maps.reserve(cameras.size());
  for (const Camera& camera : cameras) maps.push_back(OccupancyMap::Render(camera, meshes, options));
  return maps;
}

}  // namespace tcap
