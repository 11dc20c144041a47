#include "orchestration/security/documents.h"

#include <fmt/format.h>

#include "common/dds/topics.h"

namespace tcap::security {
namespace {

namespace t = dds::topic_names;

// One <publish> or <subscribe> rule per grant (DDS Security 1.1, 9.4.1.3.2.3).
std::string Rules(const char* kind, const std::vector<TopicGrant>& grants) {
  std::string out;
  for (const TopicGrant& grant : grants) {
    out += fmt::format("        <{}>\n          <topics>\n", kind);
    for (const auto& topic : grant.topics) out += fmt::format("            <topic>{}</topic>\n", topic);
    out += "          </topics>\n";
    if (!grant.partitions.empty()) {
      out += "          <partitions>\n";
      for (const auto& partition : grant.partitions)
        out += fmt::format("            <partition>{}</partition>\n", partition);
      out += "          </partitions>\n";
    }
    out += fmt::format("        </{}>\n", kind);
  }
  return out;
}

}  // namespace

std::vector<NodeGrant> RigGrants(const ClusterConfig& config) {
  auto s = [](std::string_view v) { return std::string(v); };
  const std::vector<std::string> from_edge = {s(t::kBodyDetections), s(t::kPartObservations), s(t::kCalibration)};
  // Fusion serves every camera of its calibration, which may have more than the config
  // lists: a pattern (permissions match partitions with fnmatch) that every camera's
  // partition matches, and no other ('*' in a camera name is escaped).
  const std::vector<std::string> every_camera = {dds::CameraPartition("") + "*"};
  std::vector<NodeGrant> grants;
  grants.push_back({"fusion",
                    {{{s(t::kSkeletons), s(t::kHealth)}, {}}, {{s(t::kVisibilityMasks)}, every_camera}},
                    {{{s(t::kHealth)}, {}}, {{s(t::kBodyDetections), s(t::kPartObservations)}, every_camera}}});
  for (const CameraNodeConfig& cam : config.cameras) {
    const std::vector<std::string> own = {dds::CameraPartition(cam.id)};
    grants.push_back({"edge-" + cam.id,
                      {{{s(t::kHealth)}, {}}, {from_edge, own}},
                      {{{s(t::kSkeletons), s(t::kHealth)}, {}}, {{s(t::kVisibilityMasks)}, own}}});
  }
  grants.push_back({"monitor", {}, {{{s(t::kHealth)}, {}}}});
  return grants;
}

std::string GovernanceXml(int domain) {
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- tcap: the rig's DDS Security governance, written and signed by `tcap security init`. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id>{}</id>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)",
                     domain);
}

std::string PermissionsXml(const NodeGrant& grant, const std::string& subject, int domain,
                           const std::string& not_before, const std::string& not_after) {
  const std::string rules = Rules("publish", grant.publish) + Rules("subscribe", grant.subscribe);
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- tcap: the permissions of node '{0}', written and signed by `tcap security init`. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{0}">
      <subject_name>{1}</subject_name>
      <validity>
        <not_before>{2}</not_before>
        <not_after>{3}</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id>{4}</id>
        </domains>
{5}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
                     grant.node, subject, not_before, not_after, domain, rules);
}

}  // namespace tcap::security
