#include "fusion/node/fusion_endpoints.h"

namespace tcap {

FusionEndpoints::FusionEndpoints(const FusionNodeOptions& options, const std::vector<Camera>& cameras)
    : participant(options.dds),
      detections_topic(participant),
      skeletons_topic(participant),
      health_topic(participant),
      parts_topic(participant),
      skeletons_writer(participant, skeletons_topic),
      health_writer(participant, health_topic),
      waitset(participant) {
  detections_readers.reserve(cameras.size());
  data.reserve(cameras.size());
  for (const Camera& camera : cameras) {
    detections_readers.emplace_back(participant, detections_topic,
                                    dds::CameraQos<tcap_BodyDetections>(camera.name()));
    parts_readers.emplace_back(participant, parts_topic, dds::CameraQos<tcap_PartObservations>(camera.name()));
    data.emplace_back(detections_readers.back());
    waitset.Attach(data.back(), 1);
  }
  // The health reader is not on the waitset: the loop wakes at least every 100 ms anyway,
  // soon enough for 1 Hz reports, and detections keep the wake-ups they had.
  if (!options.metrics_address.empty()) health_reader.emplace(participant, health_topic);
  if (options.feedback) {
    masks_topic.emplace(participant);
    for (const Camera& camera : cameras)
      masks_writers.emplace_back(participant, *masks_topic, dds::CameraQos<tcap_VisibilityMask>(camera.name()));
  }
}

}  // namespace tcap
