#include "orchestration/cluster/recorded_rig.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "common/io/calibration_io.h"
#include "orchestration/process/run_manifest.h"
#include "edge/capture/frame_fit.h"
#include "edge/capture/frame_source.h"

namespace tcap {

long long PrepareRecordedRig(const ClusterConfig& config, const std::string& out, long long frames, std::ostream& log) {
  const std::vector<Camera> cameras = LoadCalibration(config.calibration);
  RunManifest manifest;
  manifest.calibration = std::filesystem::absolute(config.calibration).string();
  manifest.fps = config.fps;
  long long shortest = std::numeric_limits<long long>::max();
  std::string shortest_name;
  bool unequal = false;
  for (const CameraNodeConfig& node : config.cameras) {
    const auto camera = std::find_if(cameras.begin(), cameras.end(), [&](const Camera& c) { return c.name() == node.id; });
    if (camera == cameras.end())
      throw std::runtime_error("camera " + node.id + " is not in the calibration " + config.calibration);
    const std::unique_ptr<FrameSource> source = OpenFrameSource(node.source.frames);
    const FrameFit fit = FitFramesToCalibration(node.id, source->Name(), source->ImageSize(),
                                                {camera->width(), camera->height()});
    const long long count = std::max(0, source->FrameCount().value_or(0) - node.source.offset);
    if (shortest != std::numeric_limits<long long>::max() && count != shortest) unequal = true;
    if (count < shortest) {
      shortest = count;
      shortest_name = node.id;
    }
    const bool video = node.source.kind == CameraSourceConfig::Kind::kVideo;
    manifest.cameras.push_back({node.id, std::filesystem::absolute(node.source.frames).string(),
                                video ? "video" : "images", node.source.offset, fit.frames.width, fit.frames.height,
                                FrameSizeRuleName(fit.rule)});
  }
  if (unequal)
    log << fmt::format("tcap cluster: the inputs have different frame counts (after offsets); the run stops at the "
                       "shortest, {} with {} frames\n", shortest_name, shortest);
  manifest.frames = static_cast<int>(frames > 0 ? std::min(frames, shortest) : shortest);
  // The manifest lists cameras in rig order (the recording's): the calibration's.
  std::sort(manifest.cameras.begin(), manifest.cameras.end(),
            [&](const RunCameraInput& a, const RunCameraInput& b) { return a.name < b.name; });
  WriteRunManifest(RunManifestPath(out), manifest);
  return manifest.frames;
}

}  // namespace tcap
