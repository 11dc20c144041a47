#pragma once
// Shared helpers of the DDS tests: a per-process domain on the loopback config, unique
// topic names, and waiting for data with a bound.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>

#include "common/dds/config.h"
#include "common/dds/participant.h"
#include "common/dds/waitset.h"

namespace tcap::dds::testing {

// A domain id derived from the PID, so that test processes running at the same time (other
// sessions, ctest -j) use different domains. Kept in [1, 200] so that the id and id + 1
// (used by the cross-domain test) fit Cyclone's port mapping (ids up to 232).
inline dds_domainid_t TestDomainId() { return 1 + static_cast<dds_domainid_t>(getpid() % 200); }

// A participant in the test domain with the loopback-only config: no test traffic leaves
// the host, and no multicast is sent.
inline Participant LoopbackParticipant(dds_domainid_t domain = TestDomainId()) {
  return Participant(domain, LoopbackConfigXml());
}

// A topic name unique to this process and call, so even a domain id collision between two
// processes cannot mix their samples.
inline std::string UniqueTopic(const std::string& base) {
  static std::atomic<int> counter{0};
  return base + "_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
}

// Waits (at most `timeout`) until `reader` holds a sample; true when it does.
template <typename ReaderT>
bool WaitForData(const Participant& participant, const ReaderT& reader,
                 std::chrono::milliseconds timeout = std::chrono::milliseconds(2000)) {
  WaitSet waitset(participant);
  ReadCondition data(reader);
  waitset.Attach(data, 1);
  return !waitset.Wait(timeout).empty();
}

}  // namespace tcap::dds::testing
