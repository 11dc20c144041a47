// Two processes on one host find each other and exchange data with the loopback config:
// unicast discovery on 127.0.0.1, which is what a single-machine cluster relies on.

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "common/dds/convert.h"
#include "dds_test_util.h"

extern char** environ;

namespace tcap::dds {
namespace {

using testing::TestDomainId;
using testing::UniqueTopic;

constexpr const char* kTopicEnv = "TCAP_DDS_TEST_CHILD_TOPIC";
constexpr const char* kDomainEnv = "TCAP_DDS_TEST_CHILD_DOMAIN";
// Not more than the skeletons preset's keep-last depth (4): a burst of more could, by design,
// push the oldest out of the reader's history before the parent takes it.
constexpr uint64_t kFrames = 4;

// The child's work: publish kFrames skeletons on the parent's topic, then wait until the
// parent acknowledged them. Returns the process exit code.
int ChildPublish(const char* topic_name, dds_domainid_t domain) {
  Participant participant(domain, LoopbackConfigXml());
  Topic<tcap_Skeletons> topic(participant, topic_name);
  Writer<tcap_Skeletons> writer(participant, topic);
  if (!writer.WaitForReaders(1, std::chrono::seconds(5))) return 2;  // parent not discovered
  for (uint64_t f = 1; f <= kFrames; ++f) {
    SkeletonsMessage m;
    m.header = Header{-1, f, static_cast<int64_t>(f), 0, "child"};
    if (!writer.WriteStamped(*ToWire(m))) return 3;
  }
  return writer.WaitForAcks(std::chrono::seconds(5)) ? 0 : 4;
}

// Started with the environment variables set, this binary is the child: it publishes and
// exits during static initialisation, before GoogleTest lists or runs anything.
const int kChildHook = [] {
  const char* topic_name = std::getenv(kTopicEnv);
  const char* domain = std::getenv(kDomainEnv);
  if (topic_name == nullptr || domain == nullptr) return 0;
  int rc = 1;
  try {
    rc = ChildPublish(topic_name, static_cast<dds_domainid_t>(std::atoi(domain)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "child publisher: %s\n", e.what());
  }
  std::_Exit(rc);  // every DDS entity is already deleted; skip the rest of the process
}();

TEST(DdsInterprocessTest, ProcessesDiscoverEachOtherOverLoopback) {
  Participant participant = testing::LoopbackParticipant();
  const std::string topic_name = UniqueTopic("interprocess");
  Topic<tcap_Skeletons> topic(participant, topic_name);
  Reader<tcap_Skeletons> reader(participant, topic);

  // The child is this test binary (see kChildHook).
  std::string self(4096, '\0');
  const ssize_t len = readlink("/proc/self/exe", self.data(), self.size() - 1);
  ASSERT_GT(len, 0);
  self.resize(static_cast<size_t>(len));
  std::vector<char*> argv = {self.data(), nullptr};
  std::vector<std::string> env_strings = {std::string(kTopicEnv) + "=" + topic_name,
                                          std::string(kDomainEnv) + "=" + std::to_string(TestDomainId())};
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  envp.push_back(nullptr);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, self.c_str(), nullptr, nullptr, argv.data(), envp.data()), 0);

  std::vector<uint64_t> frames;
  std::string node;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(8);
  while (frames.size() < kFrames && std::chrono::steady_clock::now() < deadline) {
    if (!testing::WaitForData(participant, reader, std::chrono::milliseconds(500))) continue;
    reader.Take([&](const tcap_Skeletons& s, const dds_sample_info_t&) {
      frames.push_back(s.header.frame_id);
      node = StringOf(s.header.node_id);
    });
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "child publisher exit status " << WEXITSTATUS(status) << " (2: parent not discovered, 3: write, 4: acks)";
  EXPECT_EQ(frames, (std::vector<uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(node, "child");
}

}  // namespace
}  // namespace tcap::dds
