#pragma once
/// @file The edge node's part stage, as plain functions the node and offline checks share:
/// which people a frame is bootstrapped with (from the skeletons fusion sent back) and the
/// bootstrapping of one frame over a PartSource.

#include <cstdint>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "edge/bootstrap/part_bootstrapper.h"
#include "edge/node/part_source.h"

namespace tcap {

/// Whether and how an edge bootstraps hands and faces.
enum class PartMode {
  kOff,  ///< no part observations
  /// RoIs from the skeletons of the same frame: after publishing frame t's detections the
  /// edge waits for fusion's skeletons of frame t (up to a deadline), then bootstraps and
  /// publishes frame t's part observations. Costs one round trip per frame; a missed
  /// deadline costs that frame's parts, never the next frame's detections.
  kSynchronous,
  /// RoIs from frame t - 1's skeletons moved forward to frame t (PredictPeople, constant
  /// velocity from t - 2): no wait, the observations go out right after frame t's detections.
  kPipelined,
};

/// "off", "sync" or "pipelined".
std::string_view PartModeName(PartMode mode);
/// The mode named by PartModeName(), or nothing for another text.
std::optional<PartMode> ParsePartMode(std::string_view name);

/// The skeletons an edge received, by frame id.
using SkeletonHistory = std::map<int64_t, std::vector<Skeleton3D>>;
/// The detections an edge made, by frame id (the last few frames the part stage still needs).
using DetectionHistory = std::map<int64_t, ViewDetections>;

/// The history of every frame of `frames` (frame id = index), for offline use.
DetectionHistory DetectionHistoryOf(const std::vector<ViewDetections>& frames);

/// The people frame `frame` is bootstrapped with in `mode` (not kOff), or nothing when the
/// skeletons it needs are not in `skeletons`: kSynchronous associates frame `frame`'s
/// skeletons with `detections.at(frame)` (AssociateInView); kPipelined associates frames
/// frame - 1 and frame - 2 with their own detections and moves the former forward with
/// PredictPeople (frame - 2 may be missing: no motion then). Frames without detections
/// (outside `detections`) count as missing.
std::optional<std::vector<PersonInView>> EdgePeopleForFrame(PartMode mode, const Camera& camera, int64_t frame,
                                                            const SkeletonHistory& skeletons,
                                                            const DetectionHistory& detections,
                                                            double max_pixels);

/// Bootstraps frame `frame` of view `view` for `people` with the backends `source` gives
/// for it; an empty result when the source has nothing for the frame.
/// @throws std::invalid_argument as PartBootstrapper::Run does.
std::vector<PartObservation> BootstrapEdgeFrame(const PartBootstrapper& bootstrapper, const Camera& camera, int view,
                                                int frame, const std::vector<PersonInView>& people, PartSource& source,
                                                BootstrapStats* stats = nullptr);

}  // namespace tcap
