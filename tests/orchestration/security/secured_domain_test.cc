// A domain secured with the files of `tcap security init` refuses outsiders: a raw
// participant without certificates, and one with a valid identity but no permission for the
// topic, can neither read nor write it; tampered permissions are refused before Cyclone
// runs and by Cyclone itself. The legitimate side runs in a child process (this binary,
// started with environment variables) so that its participants never share a Cyclone
// domain instance with the outsider's.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "common/dds/config.h"
#include "common/dds/convert.h"
#include "common/dds/security.h"
#include "common/dds/topics.h"
#include "common/io/io_error.h"
#include "orchestration/security/pki.h"
#include "orchestration/security/security_init.h"
#include "tests/orchestration/process/process_test_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
namespace names = dds::topic_names;

constexpr const char* kDirEnv = "TCAP_SECURITY_TEST_DIR";
constexpr const char* kDomainEnv = "TCAP_SECURITY_TEST_DOMAIN";
constexpr auto kChildRun = std::chrono::seconds(8);

dds_domainid_t TestDomain() { return static_cast<dds_domainid_t>(150 + getpid() % 40); }

// The grants of a two-camera rig (cameras "0" and "1"): its edges, fusion and the monitor,
// an identity that may only read health.
std::vector<security::NodeGrant> TestGrants() {
  ClusterConfig rig;
  rig.cameras = {{"0", "localhost", {}}, {"1", "localhost", {}}};
  return security::RigGrants(rig);
}

// The detections QoS in camera `camera`'s partition, where edge-`camera` writes them.
dds::Qos DetectionsOf(const std::string& camera) { return dds::CameraQos<tcap_BodyDetections>(camera); }

void WriteDetection(dds::Writer<tcap_BodyDetections>& writer, const std::string& node, uint64_t frame) {
  dds::Owned<tcap_BodyDetections> sample;
  dds::ToWire(dds::Header{0, frame, 0, 0, node}, &sample->header);
  writer.Write(*sample);
}

// A child process: role "edge-0" writes detections marked "legit" for kChildRun; role
// "fusion" reads them as long and exits 0 when it read legit samples and nothing else, 10
// when it read a foreign one, 11 when it read nothing. One secured identity per process:
// Cyclone 0.10 applies the first participant's permissions to every participant of a
// domain instance.
int ChildRun(const std::string& dir, dds_domainid_t domain, const std::string& role) {
  dds::Participant participant({domain, dds::LoopbackConfigXml(), dir + "/" + role});
  dds::Topic<tcap_BodyDetections> topic(participant);
  const auto end = std::chrono::steady_clock::now() + kChildRun;
  if (role == "edge-0") {
    dds::Writer<tcap_BodyDetections> writer(participant, topic, DetectionsOf("0"));
    for (uint64_t frame = 0; std::chrono::steady_clock::now() < end; ++frame) {
      WriteDetection(writer, "legit", frame);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }
  dds::Reader<tcap_BodyDetections> reader(participant, topic, DetectionsOf("0"));
  int legit = 0, foreign = 0;
  while (std::chrono::steady_clock::now() < end) {
    reader.Take([&](const tcap_BodyDetections& s, const dds_sample_info_t&) {
      (std::string(s.header.node_id) == "legit" ? legit : foreign)++;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::fprintf(stderr, "secured reader: legit %d foreign %d\n", legit, foreign);
  return foreign > 0 ? 10 : legit == 0 ? 11 : 0;
}

constexpr const char* kRoleEnv = "TCAP_SECURITY_TEST_ROLE";

const int kChildHook = [] {
  const char* dir = std::getenv(kDirEnv);
  const char* domain = std::getenv(kDomainEnv);
  const char* role = std::getenv(kRoleEnv);
  if (dir == nullptr || domain == nullptr || role == nullptr) return 0;
  int rc = 1;
  try {
    rc = ChildRun(dir, static_cast<dds_domainid_t>(std::atoi(domain)), role);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "secured child: %s\n", e.what());
  }
  std::_Exit(rc);
}();

class SecuredDomain : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tcap_secured_domain_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    security::WriteRigSecurity(TestGrants(), TestDomain(), dir_.string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Starts the secured child of `role` on this test's domain (log: DIR/<role>.log).
  pid_t StartChild(const std::string& role) {
    setenv(kDirEnv, dir_.c_str(), 1);
    setenv(kDomainEnv, std::to_string(TestDomain()).c_str(), 1);
    setenv(kRoleEnv, role.c_str(), 1);
    char self[4096] = {};
    const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
    const pid_t pid = n > 0 ? testing_process::SpawnLogged({self}, (dir_ / (role + ".log")).string()) : -1;
    unsetenv(kDirEnv);
    unsetenv(kDomainEnv);
    unsetenv(kRoleEnv);
    return pid;
  }

  // The secured edge and fusion children.
  void StartRig() {
    writer_ = StartChild("edge-0");
    reader_ = StartChild("fusion");
    ASSERT_GT(writer_, 0);
    ASSERT_GT(reader_, 0);
  }

  // The children's verdict (see ChildRun) after they ran their course: 0 when fusion read
  // the edge's samples and nothing else.
  int RigVerdict() {
    const auto limit = std::chrono::duration_cast<std::chrono::seconds>(kChildRun) + std::chrono::seconds(30);
    EXPECT_EQ(testing_process::WaitExit(writer_, limit), 0) << testing_process::Slurp(dir_ / "edge-0.log");
    return testing_process::WaitExit(reader_, limit);
  }
  std::string ReaderLog() const { return testing_process::Slurp(dir_ / "fusion.log"); }

  pid_t writer_ = -1, reader_ = -1;

  fs::path dir_;
};

TEST_F(SecuredDomain, AParticipantWithoutCertificatesNeitherReadsNorWrites) {
  StartRig();
  int read = 0;
  {
    dds::Participant outsider(TestDomain(), dds::LoopbackConfigXml());
    dds::Topic<tcap_BodyDetections> topic(outsider);
    dds::Writer<tcap_BodyDetections> writer(outsider, topic, DetectionsOf("0"));
    dds::Reader<tcap_BodyDetections> reader(outsider, topic, DetectionsOf("0"));
    const auto end = std::chrono::steady_clock::now() + kChildRun - std::chrono::seconds(1);
    for (uint64_t frame = 0; std::chrono::steady_clock::now() < end; ++frame) {
      WriteDetection(writer, "outsider", frame);
      // Its own samples come back to it; the edge's must not.
      reader.Take([&](const tcap_BodyDetections& s, const dds_sample_info_t&) {
        read += std::string(s.header.node_id) == "legit";
      });
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(writer.MatchedReaders(), 1);  // only its own reader
  }
  // Fusion read the edge's samples and none of the outsider's.
  EXPECT_EQ(RigVerdict(), 0) << ReaderLog();
  EXPECT_EQ(read, 0);
}

TEST_F(SecuredDomain, AValidIdentityWithoutPermissionForTheTopicNeitherReadsNorWrites) {
  StartRig();
  {
    // The monitor's identity is valid (it joins the domain and may read health) ...
    dds::Participant monitor({TestDomain(), dds::LoopbackConfigXml(), (dir_ / "monitor").string()});
    dds::Topic<tcap_NodeHealth> health(monitor);
    EXPECT_NO_THROW({ dds::Reader<tcap_NodeHealth> reader(monitor, health); });
    // ... but its permissions grant nothing on the detections: no topic, or no reader and
    // no writer on it.
    std::optional<dds::Topic<tcap_BodyDetections>> topic;
    try {
      topic.emplace(monitor);
    } catch (const dds::DdsError& e) {
      EXPECT_EQ(e.rc(), DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) << e.what();
    }
    if (topic) {
      EXPECT_THROW({ dds::Writer<tcap_BodyDetections> w(monitor, *topic, DetectionsOf("0")); }, dds::DdsError);
      EXPECT_THROW({ dds::Reader<tcap_BodyDetections> r(monitor, *topic, DetectionsOf("0")); }, dds::DdsError);
    }
  }
  {
    // An edge identity may write detections but not read them (a participant of its own
    // domain instance: the monitor's is deleted with it).
    dds::Participant edge({TestDomain(), dds::LoopbackConfigXml(), (dir_ / "edge-0").string()});
    dds::Topic<tcap_BodyDetections> edge_topic(edge);
    EXPECT_NO_THROW({ dds::Writer<tcap_BodyDetections> w(edge, edge_topic, DetectionsOf("0")); });
    EXPECT_THROW({ dds::Reader<tcap_BodyDetections> r(edge, edge_topic, DetectionsOf("0")); }, dds::DdsError);
  }
  EXPECT_EQ(RigVerdict(), 0) << ReaderLog();
}

// Creates a T writer (or reader) in camera `camera`'s partition, or in the default one when
// `camera` is empty; Cyclone's verdict: 0 when created, else its return code.
template <typename T, bool kWriter>
dds_return_t Create(const dds::Participant& p, const dds::Topic<T>& topic, const std::string& camera) {
  const dds::Qos qos = camera.empty() ? dds::MakeQos(dds::TopicTraits<T>::kQos) : dds::CameraQos<T>(camera);
  try {
    if constexpr (kWriter) {
      dds::Writer<T> writer(p, topic, qos);
    } else {
      dds::Reader<T> reader(p, topic, qos);
    }
    return 0;
  } catch (const dds::DdsError& e) {
    return e.rc();
  }
}

// Issue 18: an edge with valid certificates wrote detections claiming another camera. Its
// permissions now name its own camera's partition: Cyclone refuses it a writer in any other
// (or in the default partition), for detections, part observations and calibration alike.
TEST_F(SecuredDomain, AnEdgeMayWriteOnlyInItsOwnCamerasPartition) {
  dds::Participant edge({TestDomain(), dds::LoopbackConfigXml(), (dir_ / "edge-0").string()});
  dds::Topic<tcap_BodyDetections> detections(edge);
  dds::Topic<tcap_PartObservations> parts(edge);
  dds::Topic<tcap_CameraCalibration> calibration(edge);
  constexpr dds_return_t kRefused = DDS_RETCODE_NOT_ALLOWED_BY_SECURITY;
  EXPECT_EQ((Create<tcap_BodyDetections, true>(edge, detections, "0")), 0);
  EXPECT_EQ((Create<tcap_BodyDetections, true>(edge, detections, "1")), kRefused);
  EXPECT_EQ((Create<tcap_BodyDetections, true>(edge, detections, "")), kRefused);
  EXPECT_EQ((Create<tcap_PartObservations, true>(edge, parts, "0")), 0);
  EXPECT_EQ((Create<tcap_PartObservations, true>(edge, parts, "1")), kRefused);
  EXPECT_EQ((Create<tcap_CameraCalibration, true>(edge, calibration, "0")), 0);
  EXPECT_EQ((Create<tcap_CameraCalibration, true>(edge, calibration, "1")), kRefused);
}

// An edge reads its own camera's masks only; fusion reads every camera's detections and
// writes every camera's masks, those of a camera the rig's config does not list ("7") too.
TEST_F(SecuredDomain, AnEdgeReadsOnlyItsOwnCamerasMasksAndFusionServesEveryCamera) {
  constexpr dds_return_t kRefused = DDS_RETCODE_NOT_ALLOWED_BY_SECURITY;
  {
    dds::Participant edge({TestDomain(), dds::LoopbackConfigXml(), (dir_ / "edge-0").string()});
    dds::Topic<tcap_VisibilityMask> masks(edge);
    EXPECT_EQ((Create<tcap_VisibilityMask, false>(edge, masks, "0")), 0);
    EXPECT_EQ((Create<tcap_VisibilityMask, false>(edge, masks, "1")), kRefused);
    EXPECT_EQ((Create<tcap_VisibilityMask, false>(edge, masks, "")), kRefused);
    EXPECT_EQ((Create<tcap_VisibilityMask, true>(edge, masks, "0")), kRefused);  // nor forge its own
  }
  dds::Participant fusion({TestDomain(), dds::LoopbackConfigXml(), (dir_ / "fusion").string()});
  dds::Topic<tcap_BodyDetections> detections(fusion);
  dds::Topic<tcap_VisibilityMask> masks(fusion);
  for (const std::string camera : {"0", "1", "7"}) {
    EXPECT_EQ((Create<tcap_BodyDetections, false>(fusion, detections, camera)), 0) << camera;
    EXPECT_EQ((Create<tcap_VisibilityMask, true>(fusion, masks, camera)), 0) << camera;
    EXPECT_EQ((Create<tcap_BodyDetections, true>(fusion, detections, camera)), kRefused) << camera;
  }
}

// Changes one character of the signed text of `file` (inside the XML, after signing).
void Tamper(const fs::path& file) {
  std::string text = testing_process::Slurp(file);
  const size_t at = text.find("<id>");
  ASSERT_NE(at, std::string::npos);
  text[at + 4] = text[at + 4] == '9' ? '8' : '9';
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

TEST_F(SecuredDomain, TamperedPermissionsAreRefusedWithAClearError) {
  const fs::path node = dir_ / "fusion";
  Tamper(node / std::string(dds::security_files::kPermissions));
  try {
    dds::Participant p({TestDomain(), dds::LoopbackConfigXml(), node.string()});
    FAIL() << "a participant was created with tampered permissions";
  } catch (const dds::DdsError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("permissions.p7s"), std::string::npos) << message;
    EXPECT_NE(message.find("signature does not verify"), std::string::npos) << message;
  }
  // Cyclone refuses the same files on its own (without tcap's check in front).
  namespace n = dds::security_files;
  const dds::SecurityFiles files{(node / n::kIdentityCa).string(),    (node / n::kCertificate).string(),
                                 (node / n::kPrivateKey).string(),    (node / n::kPermissionsCa).string(),
                                 (node / n::kGovernance).string(),    (node / n::kPermissions).string()};
  dds::Qos qos;
  dds::AddSecurityProperties(files, &qos);
  const dds_entity_t domain = dds_create_domain(TestDomain(), dds::LoopbackConfigXml().c_str());
  ASSERT_GT(domain, 0);
  const dds_entity_t participant = dds_create_participant(TestDomain(), qos.get(), nullptr);
  EXPECT_LT(participant, 0);
  dds_delete(domain);
}

TEST_F(SecuredDomain, TheUntamperedFilesVerifyAndAMissingFileIsNamed) {
  const fs::path node = dir_ / "edge-0";
  const std::string text = dds::VerifySignedDocument((node / "permissions.p7s").string(),
                                                     (node / "permissions_ca.pem").string());
  EXPECT_NE(text.find("<subject_name>CN=edge-0,O=tcap</subject_name>"), std::string::npos) << text;
  fs::remove(node / "identity_key.pem");
  try {
    dds::LoadSecurityFiles(node.string());
    FAIL() << "a node folder without its key was accepted";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("identity_key.pem"), std::string::npos) << e.what();
  }
}

TEST(SecurityInit, ASecondInitIntoTheSameFolderIsRefusedUnlessForced) {
  const fs::path dir = fs::temp_directory_path() / ("tcap_security_init_" + std::to_string(getpid()));
  fs::remove_all(dir);
  security::WriteRigSecurity(TestGrants(), 3, dir.string());
  EXPECT_EQ(fs::status(dir / "ca" / "ca_key.pem").permissions() & fs::perms::others_read, fs::perms::none);
  EXPECT_THROW(security::WriteRigSecurity(TestGrants(), 3, dir.string()), IoError);
  EXPECT_NO_THROW(security::WriteRigSecurity(TestGrants(), 3, dir.string(), {}, true));
  EXPECT_THROW(security::WriteRigSecurity({{"bad\"name", {}, {}}}, 3, (dir / "x").string()), std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tcap
