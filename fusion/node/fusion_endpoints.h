#pragma once
/// @file The fusion node's DDS entities (fusion_node.cc's loop owns one set per run).

#include <optional>
#include <vector>

#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "common/dds/waitset.h"
#include "common/geometry/camera.h"
#include "fusion/node/fusion_node.h"

namespace tcap {

/// The fusion node's DDS endpoints: per camera of the rig, a detections reader, a part
/// observations reader and (feedback) a masks writer in that camera's partition
/// (dds::CameraPartition), so a sample's camera is the one it came through; the rest in the
/// default partition.
struct FusionEndpoints {
  /// @throws dds::DdsError when Cyclone refuses an entity (e.g. DDS Security denies it).
  FusionEndpoints(const FusionNodeOptions& options, const std::vector<Camera>& cameras);
  dds::Participant participant;
  dds::Topic<tcap_BodyDetections> detections_topic;
  dds::Topic<tcap_Skeletons> skeletons_topic;
  dds::Topic<tcap_NodeHealth> health_topic;
  dds::Topic<tcap_PartObservations> parts_topic;
  dds::Writer<tcap_Skeletons> skeletons_writer;
  dds::Writer<tcap_NodeHealth> health_writer;
  std::vector<dds::Reader<tcap_BodyDetections>> detections_readers;  ///< by camera index
  std::vector<dds::Reader<tcap_PartObservations>> parts_readers;     ///< by camera index
  std::vector<dds::ReadCondition> data;  ///< of detections_readers (reserved: never moved once attached)
  dds::WaitSet waitset;
  std::optional<dds::Reader<tcap_NodeHealth>> health_reader;
  std::optional<dds::Topic<tcap_VisibilityMask>> masks_topic;
  std::vector<dds::Writer<tcap_VisibilityMask>> masks_writers;  ///< by camera index (feedback)
};

}  // namespace tcap
