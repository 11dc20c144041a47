#include "orchestration/sim/simulated_rig.h"

#include <memory>
#include <utility>

namespace tcap {

void AddSimulationFlags(CLI::App& app, SimulationArgs* args) {
  app.add_option("--synthetic-cameras", args->synthetic.cameras, "Use the synthetic world with this many cameras as the rig");
  app.add_option("--synthetic-people", args->synthetic.people, "People in the synthetic world")->capture_default_str();
  app.add_option("--synthetic-seed", args->synthetic.seed, "Seed of the synthetic world")->capture_default_str();
  app.add_option("--synthetic-frames", args->synthetic.frames, "Frames of the synthetic world")->capture_default_str();
  app.add_option("--synthetic-total", args->total.scenario,
                 "Use the synthetic total-capture world of this scenario (handshake, gestures, ...) as the rig; "
                 "--synthetic-seed, --synthetic-frames and --synthetic-cameras (a camera count override) apply");
}

SyntheticTotalArgs CompleteTotalArgs(const SimulationArgs& args, double fps) {
  SyntheticTotalArgs total = args.total;
  total.seed = args.synthetic.seed;
  total.frames = args.synthetic.frames;
  total.cameras = args.synthetic.cameras;
  total.fps = fps;
  return total;
}

std::optional<SimulatedRig> SimulatedRigFor(const SimulationArgs& args, double fps) {
  if (!args.enabled()) return std::nullopt;
  SimulatedRig rig;
  rig.name = "synthetic";
  if (args.total.enabled()) {
    const SyntheticTotalArgs total = CompleteTotalArgs(args, fps);
    rig.cameras = SyntheticTotalCameras(total);
    rig.has_parts = true;
    rig.open = [total](int index, bool parts) {
      auto source = std::make_unique<SyntheticTotalSource>(total, index);
      SimulatedCamera camera;
      camera.detections = source->detections();
      if (parts) camera.parts = std::move(source);
      return camera;
    };
    return rig;
  }
  SyntheticRigArgs synthetic = args.synthetic;
  synthetic.fps = fps;
  rig.cameras = SyntheticRigCameras(synthetic);
  rig.open = [synthetic](int index, bool) { return SimulatedCamera{SyntheticCameraFrames(synthetic, index), nullptr}; };
  return rig;
}

}  // namespace tcap
