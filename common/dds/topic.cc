#include "common/dds/topic.h"


namespace tcap::dds::detail {
namespace {

// A waitset on one entity's status condition, deleted on every exit path.
class StatusWait {
 public:
  StatusWait(const Entity& entity, uint32_t status) : entity_(entity) {
    Check(dds_set_status_mask(entity.handle(), status), "dds_set_status_mask", entity.description());
    const dds_entity_t participant = Check(dds_get_participant(entity.handle()), "dds_get_participant", entity.description());
    waitset_ = Check(dds_create_waitset(participant), "dds_create_waitset", entity.description());
    const dds_return_t rc = dds_waitset_attach(waitset_, entity.handle(), 0);
    if (rc < 0) {
      dds_delete(waitset_);
      throw DdsError("dds_waitset_attach", entity.description(), rc);
    }
  }
  ~StatusWait() { dds_delete(waitset_); }
  StatusWait(const StatusWait&) = delete;
  StatusWait& operator=(const StatusWait&) = delete;

  // Blocks until the status changes or `ns` passed.
  void Wait(dds_duration_t ns) {
    Check(dds_waitset_wait(waitset_, nullptr, 0, ns), "dds_waitset_wait", entity_.description());
  }

 private:
  const Entity& entity_;
  dds_entity_t waitset_ = 0;
};

}  // namespace

dds_entity_t CreateTopic(const Participant& participant, const dds_topic_descriptor_t& descriptor,
                         const std::string& name) {
  return Check(dds_create_topic(participant.handle(), &descriptor, name.c_str(), nullptr, nullptr), "dds_create_topic",
               "topic '" + name + "' of type " + descriptor.m_typename + " in " + participant.description());
}

dds_entity_t CreateWriter(const Participant& participant, const Entity& topic, const Qos& qos) {
  return Check(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr), "dds_create_writer",
               "writer on " + topic.description() + " in " + participant.description());
}

dds_entity_t CreateReader(const Participant& participant, const Entity& topic, const Qos& qos) {
  return Check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr), "dds_create_reader",
               "reader on " + topic.description() + " in " + participant.description());
}

bool Write(const Entity& writer, const void* sample) {
  const dds_return_t rc = dds_write(writer.handle(), sample);
  if (rc == DDS_RETCODE_TIMEOUT) return false;  // reliable history full for max_blocking_time
  Check(rc, "dds_write", writer.description());
  return true;
}

int MatchedCount(const Entity& entity, bool writer_side) {
  if (writer_side) {
    dds_publication_matched_status_t st;
    Check(dds_get_publication_matched_status(entity.handle(), &st), "dds_get_publication_matched_status",
          entity.description());
    return static_cast<int>(st.current_count);
  }
  dds_subscription_matched_status_t st;
  Check(dds_get_subscription_matched_status(entity.handle(), &st), "dds_get_subscription_matched_status",
        entity.description());
  return static_cast<int>(st.current_count);
}

bool WaitForMatches(const Entity& entity, bool writer_side, int count, std::chrono::milliseconds timeout) {
  StatusWait wait(entity, writer_side ? DDS_PUBLICATION_MATCHED_STATUS : DDS_SUBSCRIPTION_MATCHED_STATUS);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    // Reading the status also resets its trigger, so the next Wait blocks until a change.
    if (MatchedCount(entity, writer_side) >= count) return true;
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    wait.Wait(left.count());
  }
}

bool WaitForAcks(const Entity& writer, std::chrono::milliseconds timeout) {
  const dds_return_t rc = dds_wait_for_acks(writer.handle(), DDS_MSECS(timeout.count()));
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  Check(rc, "dds_wait_for_acks", writer.description());
  return true;
}

int TakeLoans(const Entity& reader, void** buffers, dds_sample_info_t* infos, size_t capacity) {
  // buffers[0] == nullptr asks Cyclone to lend its own samples (no copy).
  return Check(dds_take(reader.handle(), buffers, infos, capacity, static_cast<uint32_t>(capacity)), "dds_take",
               reader.description());
}

void ReturnLoans(const Entity& reader, void** buffers, int count) noexcept {
  if (count > 0) dds_return_loan(reader.handle(), buffers, count);
}

int TakeInto(const Entity& reader, void** buffers, dds_sample_info_t* infos, size_t capacity) {
  return Check(dds_take(reader.handle(), buffers, infos, capacity, static_cast<uint32_t>(capacity)), "dds_take",
               reader.description());
}

}  // namespace tcap::dds::detail
