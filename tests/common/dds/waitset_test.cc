// Waitsets never block forever: timeouts, guard conditions and read conditions.

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "common/dds/convert.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;
using testing::LoopbackParticipant;
using testing::UniqueTopic;

constexpr WaitSet::Token kData = 1, kStop = 2;

TEST(DdsWaitSetTest, WaitWithNothingPublishedReturnsAfterTimeout) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_Skeletons> topic(participant, UniqueTopic("idle"));
  Reader<tcap_Skeletons> reader(participant, topic);
  ReadCondition data(reader);
  WaitSet waitset(participant);
  waitset.Attach(data, kData);

  const auto start = steady_clock::now();
  const std::vector<WaitSet::Token> woke = waitset.Wait(milliseconds(150));
  const auto elapsed = steady_clock::now() - start;
  EXPECT_TRUE(woke.empty());
  EXPECT_GE(elapsed, milliseconds(140));
  EXPECT_LT(elapsed, milliseconds(1500));
}

TEST(DdsWaitSetTest, GuardConditionWakesAWaitFromAnotherThread) {
  Participant participant = LoopbackParticipant();
  GuardCondition stop(participant);
  WaitSet waitset(participant);
  waitset.Attach(stop, kStop);
  EXPECT_FALSE(stop.triggered());

  std::thread stopper([&] {
    std::this_thread::sleep_for(milliseconds(50));
    stop.Trigger();
  });
  const auto start = steady_clock::now();
  const std::vector<WaitSet::Token> woke = waitset.Wait(std::chrono::seconds(10));
  const auto elapsed = steady_clock::now() - start;
  stopper.join();
  EXPECT_EQ(woke, std::vector<WaitSet::Token>{kStop});
  EXPECT_LT(elapsed, std::chrono::seconds(5)) << "the guard must wake the wait long before its timeout";
  EXPECT_TRUE(stop.triggered());
  // Reset clears it: the next wait times out again.
  stop.Reset();
  EXPECT_FALSE(stop.triggered());
  EXPECT_TRUE(waitset.Wait(milliseconds(20)).empty());
}

TEST(DdsWaitSetTest, ReadConditionWakesOnDataAndReportsItsToken) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_Skeletons> topic(participant, UniqueTopic("data"));
  Reader<tcap_Skeletons> reader(participant, topic);
  Writer<tcap_Skeletons> writer(participant, topic);
  ReadCondition data(reader);
  GuardCondition stop(participant);
  WaitSet waitset(participant);
  waitset.Attach(data, kData);
  waitset.Attach(stop, kStop);

  SkeletonsMessage m;
  m.header.frame_id = 3;
  ASSERT_TRUE(writer.Write(*ToWire(m)));
  EXPECT_EQ(waitset.Wait(std::chrono::seconds(2)), std::vector<WaitSet::Token>{kData});
  EXPECT_EQ(reader.Take([](const tcap_Skeletons& s, const dds_sample_info_t&) { EXPECT_EQ(s.header.frame_id, 3u); }), 1u);
  // Once taken, the read condition no longer triggers.
  EXPECT_TRUE(waitset.Wait(milliseconds(20)).empty());

  waitset.Detach(data);
  ASSERT_TRUE(writer.Write(*ToWire(m)));
  EXPECT_TRUE(waitset.Wait(milliseconds(20)).empty()) << "a detached condition must not wake the waitset";
}

TEST(DdsWaitSetTest, UnboundedTimeoutsAreRejected) {
  Participant participant = LoopbackParticipant();
  WaitSet waitset(participant);
  EXPECT_THROW(waitset.Wait(std::chrono::nanoseconds::max()), std::invalid_argument);
  EXPECT_THROW(waitset.Wait(milliseconds(-1)), std::invalid_argument);
}

}  // namespace
}  // namespace tcap::dds
