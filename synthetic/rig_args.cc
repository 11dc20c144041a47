#include "synthetic/rig_args.h"

#include <stdexcept>
#include <string>

#include "synthetic/world.h"

namespace tcap {
namespace {

SyntheticWorldOptions WorldOptions(const SyntheticRigArgs& args) {
  SyntheticWorldOptions o;
  o.camera_count = args.cameras;
  o.person_count = args.people;
  o.seed = args.seed;
  o.frame_count = args.frames;
  o.fps = args.fps;
  o.Validate();
  return o;
}

}  // namespace

std::vector<Camera> SyntheticRigCameras(const SyntheticRigArgs& args) { return SyntheticWorld(WorldOptions(args)).cameras(); }

std::vector<ViewDetections> SyntheticCameraFrames(const SyntheticRigArgs& args, int camera) {
  const SyntheticWorld world(WorldOptions(args));
  if (camera < 0 || camera >= args.cameras)
    throw std::invalid_argument("synthetic rig: camera " + std::to_string(camera) + " outside 0.." +
                                std::to_string(args.cameras - 1));
  std::vector<ViewDetections> frames;
  frames.reserve(args.frames);
  for (int t = 0; t < args.frames; ++t) frames.push_back(world.CameraDetections(t, camera));
  return frames;
}

}  // namespace tcap
