#pragma once
/// @file What a cluster of recorded cameras (video files, image folders) is run on: every
/// input opened once before the nodes start, to find the shortest (a rig runs to it, and
/// says so) and to write the run's manifest (RunManifest) for `tcap render` and `tcap report`.

#include <ostream>
#include <string>

#include "orchestration/cluster/cluster_config.h"

namespace tcap {

/// Opens every camera's input of `config` (a FromFrames() rig), writes `<out>/inputs.json`
/// and returns the frames the run covers: `frames` when > 0 and available, else the
/// shortest input's count after its offset. Unequal counts are said on `log`.
/// @throws std::runtime_error naming the camera whose input cannot be opened, or whose
/// frames do not fit its calibration (FitFramesToCalibration), with the fix.
long long PrepareRecordedRig(const ClusterConfig& config, const std::string& out, long long frames, std::ostream& log);

}  // namespace tcap
