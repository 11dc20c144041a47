#include "orchestration/security/documents.h"

#include <fmt/format.h>

#include "common/dds/topics.h"

namespace tcap::security {
namespace {

namespace t = dds::topic_names;

std::string TopicList(const std::vector<std::string>& topics) {
  std::string out;
  for (const auto& topic : topics) out += fmt::format("            <topic>{}</topic>\n", topic);
  return out;
}

}  // namespace

std::vector<NodeGrant> RigGrants(const ClusterConfig& config) {
  auto s = [](std::string_view v) { return std::string(v); };
  std::vector<NodeGrant> grants;
  grants.push_back({"fusion",
                    {s(t::kSkeletons), s(t::kVisibilityMasks), s(t::kHealth)},
                    {s(t::kBodyDetections), s(t::kPartObservations), s(t::kHealth)}});
  for (const CameraNodeConfig& cam : config.cameras)
    grants.push_back({"edge-" + cam.id,
                      {s(t::kBodyDetections), s(t::kPartObservations), s(t::kCalibration), s(t::kHealth)},
                      {s(t::kSkeletons), s(t::kVisibilityMasks), s(t::kHealth)}});
  grants.push_back({"monitor", {}, {s(t::kHealth)}});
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
  std::string rules;
  if (!grant.publish.empty())
    rules += "        <publish>\n          <topics>\n" + TopicList(grant.publish) + "          </topics>\n        </publish>\n";
  if (!grant.subscribe.empty())
    rules += "        <subscribe>\n          <topics>\n" + TopicList(grant.subscribe) +
             "          </topics>\n        </subscribe>\n";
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
