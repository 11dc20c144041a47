// Every DDS failure becomes a DdsError that names the call, the entity and the reason.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "common/dds/convert.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::LoopbackParticipant;
using testing::TestDomainId;
using testing::UniqueTopic;

template <typename Fn>
DdsError CaptureDdsError(Fn&& fn) {
  try {
    fn();
  } catch (const DdsError& e) {
    return e;
  }
  ADD_FAILURE() << "no DdsError thrown";
  return DdsError("none", "none", DDS_RETCODE_OK);
}

TEST(DdsErrorTest, InvalidDomainIdNamesTheCall) {
  // 1000 does not fit Cyclone's UDP port mapping: the domain cannot be created.
  const DdsError e = CaptureDdsError([] { Participant p(1000, LoopbackConfigXml()); });
  EXPECT_THAT(e.what(), AllOf(HasSubstr("dds_create_"), HasSubstr("domain 1000")));
  EXPECT_LT(e.rc(), 0);
  EXPECT_THAT(e.what(), HasSubstr(dds_strretcode(e.rc())));
}

TEST(DdsErrorTest, DefaultDomainIsRejected) {
  const DdsError e = CaptureDdsError([] { Participant p(DDS_DOMAIN_DEFAULT); });
  EXPECT_THAT(e.what(), HasSubstr("dds_create_participant"));
}

TEST(DdsErrorTest, ReaderOnTopicOfAnotherParticipantNamesCallAndEntity) {
  Participant a = LoopbackParticipant(TestDomainId());
  Participant b = LoopbackParticipant(TestDomainId() + 1);
  Topic<tcap_Skeletons> topic_of_b(b, UniqueTopic("foreign"));
  const DdsError e = CaptureDdsError([&] { Reader<tcap_Skeletons> reader(a, topic_of_b); });
  EXPECT_THAT(e.what(), AllOf(HasSubstr("dds_create_reader("), HasSubstr(topic_of_b.name()),
                              HasSubstr("domain " + std::to_string(TestDomainId()))));
  EXPECT_THAT(e.what(), HasSubstr(dds_strretcode(e.rc())));
}

TEST(DdsErrorTest, DeletedEntityNamesTheCall) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_Skeletons> topic(participant, UniqueTopic("deleted"));
  Writer<tcap_Skeletons> writer(participant, topic);
  ASSERT_EQ(dds_delete(writer.handle()), DDS_RETCODE_OK);  // behind the wrapper's back
  SkeletonsMessage m;
  const DdsError e = CaptureDdsError([&] { writer.Write(*ToWire(m)); });
  EXPECT_THAT(e.what(), AllOf(HasSubstr("dds_write("), HasSubstr("writer on '" + topic.name() + "'")));
  EXPECT_THAT(e.what(), HasSubstr(dds_strretcode(e.rc())));
  // Attaching a dead entity to a waitset fails the same way.
  WaitSet waitset(participant);
  const DdsError attach = CaptureDdsError([&] { waitset.Attach(writer, 1); });
  EXPECT_THAT(attach.what(), HasSubstr("dds_waitset_attach("));
}

TEST(DdsErrorTest, ConflictingConfigForTheSameDomainIsRefused) {
  Participant first = LoopbackParticipant();
  Participant same = LoopbackParticipant();  // same config: shares the domain
  EXPECT_EQ(same.domain_id(), first.domain_id());
  const std::string other = LoopbackConfigXml() + "<!-- different -->";
  const DdsError e = CaptureDdsError([&] { Participant p(TestDomainId(), other); });
  EXPECT_THAT(e.what(), AllOf(HasSubstr("dds_create_domain("), HasSubstr("different configuration")));
}

TEST(DdsErrorTest, MissingConfigFileNamesTheFile) {
  const DdsError e = CaptureDdsError([] { Participant p(TestDomainId(), "/nonexistent/tcap-dds.xml"); });
  EXPECT_THAT(e.what(), HasSubstr("/nonexistent/tcap-dds.xml"));
}

TEST(DdsErrorTest, InvalidXmlIsReportedByCreateDomain) {
  const DdsError e = CaptureDdsError([] {
    Participant p(TestDomainId(), "<CycloneDDS><Domain><General><NoSuchOption>1</NoSuchOption></General></Domain></CycloneDDS>");
  });
  EXPECT_THAT(e.what(), HasSubstr("dds_create_domain(domain " + std::to_string(TestDomainId()) + ")"));
}

}  // namespace
}  // namespace tcap::dds
