// The shipped Cyclone configs and the peer-list helpers.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/dds/error.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::TestDomainId;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sets an environment variable for the scope of a test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value) setenv(name, value, 1); else unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_, old_.c_str(), 1); else unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(DdsConfigTest, EmbeddedConfigsAreTheShippedFiles) {
  EXPECT_EQ(LoopbackConfigXml(), ReadFile(std::string(TCAP_DDS_CONFIG_DIR) + "/loopback.xml"));
  EXPECT_EQ(LanUnicastTemplateXml(), ReadFile(std::string(TCAP_DDS_CONFIG_DIR) + "/lan-unicast.xml"));
  EXPECT_THAT(LanUnicastTemplateXml(), HasSubstr(std::string(kPeersMarker)));
}

TEST(DdsConfigTest, LoopbackConfigUsesOnlyTheLoopbackInterface) {
  // Cyclone's config trace lists the interfaces it selected; make it write one and check.
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() / ("tcap_dds_trace_" + std::to_string(getpid()) + ".log");
  std::string xml = LoopbackConfigXml();
  const std::string tracing = "<Tracing><Category>config</Category><OutputFile>" + log.string() +
                              "</OutputFile></Tracing></Domain>";
  xml.replace(xml.find("</Domain>"), 9, tracing);
  { Participant p(TestDomainId(), xml); }
  const std::string trace = ReadFile(log.string());
  std::filesystem::remove(log);
  ASSERT_FALSE(trace.empty());
  // Cyclone logs "selected interfaces: lo (index 1 priority 2)" and "ownip: udp/127.0.0.1".
  const size_t at = trace.find("selected interfaces: ");
  ASSERT_NE(at, std::string::npos) << trace;
  const std::string selected = trace.substr(at, trace.find('\n', at) - at);
  size_t count = 0;
  for (size_t p = selected.find("(index"); p != std::string::npos; p = selected.find("(index", p + 1)) ++count;
  EXPECT_EQ(count, 1u) << selected;
  EXPECT_THAT(trace, HasSubstr("ownip: udp/127.0.0.1"));
  EXPECT_THAT(trace, HasSubstr("AllowMulticast/#text: false"));
}

TEST(DdsConfigTest, LanConfigListsEveryPeerAndCycloneAcceptsIt) {
  const std::string xml = LanUnicastConfigXml({"10.0.0.2", "fusion.local", "10.0.0.9:7412"});
  EXPECT_THAT(xml, AllOf(HasSubstr(R"(<Peer address="10.0.0.2"/>)"), HasSubstr(R"(<Peer address="fusion.local"/>)"),
                         HasSubstr(R"(<Peer address="10.0.0.9:7412"/>)"), Not(HasSubstr(std::string(kPeersMarker)))));
  EXPECT_THAT(xml, HasSubstr("<AllowMulticast>false</AllowMulticast>"));
  // Valid for Cyclone on this host; the loopback address stands in for the LAN interface
  // so that nothing is sent off the machine (peers are only contacted, never required).
  const std::string local = LanUnicastConfigXml({"127.0.0.1"}, "127.0.0.1");
  EXPECT_THAT(local, HasSubstr(R"(<NetworkInterface address="127.0.0.1"/>)"));
  EXPECT_NO_THROW(Participant p(TestDomainId(), local));
  EXPECT_THAT(LanUnicastConfigXml({"h"}, "eth0"), HasSubstr(R"(<NetworkInterface name="eth0"/>)"));
}

TEST(DdsConfigTest, MalformedPeersAreRejected) {
  EXPECT_THROW(LanUnicastConfigXml({}), std::invalid_argument);
  EXPECT_THROW(LanUnicastConfigXml({"a\"/><Peer address=\"evil"}), std::invalid_argument);
  EXPECT_THROW(LanUnicastConfigXml({"has space"}), std::invalid_argument);
  EXPECT_THROW(LanUnicastConfigXml({"ok"}, "<eth0>"), std::invalid_argument);
  EXPECT_THROW(FillPeers("<CycloneDDS/>", {"a"}), std::invalid_argument);
  EXPECT_THROW(ConfigXmlByName("multicast"), std::invalid_argument);
  EXPECT_EQ(ConfigXmlByName("loopback"), LoopbackConfigXml());
}

TEST(DdsConfigTest, ParsePeerListSplitsAtCommasAndSpaces) {
  EXPECT_EQ(ParsePeerList(" 10.0.0.2,10.0.0.3  fusion:7410,,\n"),
            (std::vector<std::string>{"10.0.0.2", "10.0.0.3", "fusion:7410"}));
  EXPECT_TRUE(ParsePeerList(" , ").empty());
}

TEST(DdsConfigTest, ConfigFileTakesPeersFromTheEnvironment) {
  const std::string path = std::string(TCAP_DDS_CONFIG_DIR) + "/lan-unicast.xml";
  {
    ScopedEnv env(kPeersEnvVar, "127.0.0.1, localhost");
    const std::string xml = ResolveConfig("file://" + path);
    EXPECT_THAT(xml, AllOf(HasSubstr(R"(<Peer address="127.0.0.1"/>)"), HasSubstr(R"(<Peer address="localhost"/>)")));
  }
  {
    ScopedEnv env(kPeersEnvVar, nullptr);
    try {
      ResolveConfig(path);
      ADD_FAILURE() << "a peer-less LAN config must be refused";
    } catch (const DdsError& e) {
      EXPECT_THAT(e.what(), HasSubstr(kPeersEnvVar));
    }
  }
  // A config without the marker needs no environment and is returned unchanged.
  EXPECT_EQ(ResolveConfig(std::string(TCAP_DDS_CONFIG_DIR) + "/loopback.xml"), LoopbackConfigXml());
  EXPECT_EQ(ResolveConfig("  <CycloneDDS/>"), "  <CycloneDDS/>");
}

TEST(DdsConfigTest, EmptyConfigFollowsCycloneddsUri) {
  {
    // Cyclone's own rule: the implicit domain reads CYCLONEDDS_URI, so a broken one fails...
    ScopedEnv env("CYCLONEDDS_URI", "<CycloneDDS><Domain><General><Bogus>1</Bogus></General></Domain></CycloneDDS>");
    EXPECT_THROW(Participant p(TestDomainId()), DdsError);
  }
  {
    // ...and a good one (here the loopback file) is used.
    const std::string uri = "file://" + std::string(TCAP_DDS_CONFIG_DIR) + "/loopback.xml";
    ScopedEnv env("CYCLONEDDS_URI", uri.c_str());
    EXPECT_NO_THROW(Participant p(TestDomainId()));
  }
  {
    // An explicit config wins over the variable.
    ScopedEnv env("CYCLONEDDS_URI", "<CycloneDDS><Domain><General><Bogus>1</Bogus></General></Domain></CycloneDDS>");
    EXPECT_NO_THROW(Participant p(TestDomainId(), LoopbackConfigXml()));
  }
}

}  // namespace
}  // namespace tcap::dds
