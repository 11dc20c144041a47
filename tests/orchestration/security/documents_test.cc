// The rig's grants and their permissions text: each edge's per-camera topics are limited to
// its own camera's partition, fusion's to every camera's (a pattern), the monitor reads
// health only.
#include "orchestration/security/documents.h"

#include <gtest/gtest.h>

#include "common/dds/topics.h"

namespace tcap {
namespace {

namespace names = dds::topic_names;

ClusterConfig TwoCameras() {
  ClusterConfig rig;
  rig.cameras = {{"left", "localhost", {}}, {"right", "localhost", {}}};
  return rig;
}

const security::NodeGrant& GrantOf(const std::vector<security::NodeGrant>& grants, const std::string& node) {
  for (const security::NodeGrant& g : grants)
    if (g.node == node) return g;
  throw std::runtime_error("no grant for " + node);
}

// The partitions `topic` is granted in by `rules`; {"(none)"} when it is not granted.
std::vector<std::string> PartitionsOf(const std::vector<security::TopicGrant>& rules, std::string_view topic) {
  for (const security::TopicGrant& rule : rules)
    for (const std::string& t : rule.topics)
      if (t == topic) return rule.partitions;
  return {"(none)"};
}

TEST(RigGrants, EachEdgeGetsItsOwnCamerasPartitionAndFusionEveryCamerasOne) {
  const auto grants = security::RigGrants(TwoCameras());
  ASSERT_EQ(grants.size(), 4u);
  const std::vector<std::string> left = {"camera_left"}, every = {"camera_*"};
  const security::NodeGrant& edge = GrantOf(grants, "edge-left");
  for (std::string_view topic : {names::kBodyDetections, names::kPartObservations, names::kCalibration})
    EXPECT_EQ(PartitionsOf(edge.publish, topic), left) << topic;
  EXPECT_EQ(PartitionsOf(edge.subscribe, names::kVisibilityMasks), left);
  EXPECT_EQ(PartitionsOf(edge.publish, names::kHealth), std::vector<std::string>{});  // the default partition
  EXPECT_EQ(PartitionsOf(edge.subscribe, names::kBodyDetections), std::vector<std::string>{"(none)"});
  EXPECT_EQ(PartitionsOf(GrantOf(grants, "edge-right").publish, names::kBodyDetections),
            std::vector<std::string>{"camera_right"});
  const security::NodeGrant& fusion = GrantOf(grants, "fusion");
  EXPECT_EQ(PartitionsOf(fusion.subscribe, names::kBodyDetections), every);
  EXPECT_EQ(PartitionsOf(fusion.subscribe, names::kPartObservations), every);
  EXPECT_EQ(PartitionsOf(fusion.publish, names::kVisibilityMasks), every);
  EXPECT_EQ(PartitionsOf(fusion.publish, names::kBodyDetections), std::vector<std::string>{"(none)"});
  const security::NodeGrant& monitor = GrantOf(grants, "monitor");
  EXPECT_TRUE(monitor.publish.empty());
  ASSERT_EQ(monitor.subscribe.size(), 1u);
  EXPECT_EQ(monitor.subscribe[0].topics, std::vector<std::string>{std::string(names::kHealth)});
}

TEST(PermissionsXml, NamesThePartitionsOfEachRule) {
  const auto grants = security::RigGrants(TwoCameras());
  const security::NodeGrant& edge = GrantOf(grants, "edge-left");
  const std::string xml = security::PermissionsXml(edge, "CN=edge-left,O=tcap", 7, "2026-01-01T00:00:00",
                                                   "2036-01-01T00:00:00");
  EXPECT_NE(xml.find("<topic>tcap_body_detections</topic>\n"
                     "            <topic>tcap_part_observations</topic>\n"
                     "            <topic>tcap_calibration</topic>\n"
                     "          </topics>\n"
                     "          <partitions>\n"
                     "            <partition>camera_left</partition>\n"
                     "          </partitions>\n"
                     "        </publish>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<topic>tcap_visibility_masks</topic>\n"
                     "          </topics>\n"
                     "          <partitions>\n"
                     "            <partition>camera_left</partition>"),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("camera_right"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
}

}  // namespace
}  // namespace tcap
