#pragma once
/// @file Typed topics, writers and readers over the idlc-generated C structs, and Owned<T>,
/// the owner of one such struct and of the memory hanging off it.

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/dds/entity.h"
#include "common/dds/error.h"
#include "common/dds/participant.h"
#include "common/dds/qos.h"

namespace tcap::dds {

/// Per generated type T: `Descriptor()` (the idlc topic descriptor T_desc), `kName` (the
/// default topic name) and `kQos` (its preset). Specialised in topics.h for the tcap types.
template <typename T>
struct TopicTraits;

/// A generated C struct that has TopicTraits.
template <typename T>
concept TopicType = requires {
  { TopicTraits<T>::Descriptor() } -> std::same_as<const dds_topic_descriptor_t&>;
  TopicTraits<T>::kName;
  TopicTraits<T>::kQos;
};

/// Wall-clock time in ns since the Unix epoch (Cyclone's dds_time), the clock of every
/// *_time_ns field: capture and send times from different hosts compare when the hosts'
/// clocks are synchronised.
inline int64_t WallClockNs() { return dds_time(); }

/// Owns one generated sample and everything it points to: starts zeroed, and frees its
/// sequences with dds_sample_free(DDS_FREE_CONTENTS) on destruction. Fill its sequences
/// with AllocSequence (sequence.h). Move-only, because the C struct holds raw pointers.
template <TopicType T>
class Owned {
 public:
  /// A zeroed sample: empty sequences, empty strings, zero numbers.
  Owned() : value_{} {}
  /// Frees every sequence the sample owns.
  ~Owned() { Free(); }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  /// Takes `other`'s contents; `other` is left zeroed.
  Owned(Owned&& other) noexcept : value_(other.value_) { other.value_ = T{}; }
  /// Frees this sample's contents, then takes `other`'s; `other` is left zeroed.
  Owned& operator=(Owned&& other) noexcept {
    if (this != &other) {
      Free();
      value_ = other.value_;
      other.value_ = T{};
    }
    return *this;
  }

  /// The sample.
  T& operator*() { return value_; }
  /// The sample.
  const T& operator*() const { return value_; }
  /// Member access on the sample.
  T* operator->() { return &value_; }
  /// Member access on the sample.
  const T* operator->() const { return &value_; }
  /// The sample, for C calls.
  T* get() { return &value_; }

 private:
  void Free() noexcept { dds_sample_free(&value_, &TopicTraits<T>::Descriptor(), DDS_FREE_CONTENTS); }
  static_assert(std::is_trivially_copyable_v<T>, "generated C structs are plain data");
  T value_;
};

namespace detail {
// The untyped parts of topics, writers and readers (topic.cc): one place for the C calls
// and their error messages.
dds_entity_t CreateTopic(const Participant& participant, const dds_topic_descriptor_t& descriptor,
                         const std::string& name);
dds_entity_t CreateWriter(const Participant& participant, const Entity& topic, const Qos& qos);
dds_entity_t CreateReader(const Participant& participant, const Entity& topic, const Qos& qos);
bool Write(const Entity& writer, const void* sample);
bool WaitForMatches(const Entity& entity, bool writer_side, int count, std::chrono::milliseconds timeout);
bool WaitForAcks(const Entity& writer, std::chrono::milliseconds timeout);
int MatchedCount(const Entity& entity, bool writer_side);
int TakeLoans(const Entity& reader, void** buffers, dds_sample_info_t* infos, size_t capacity);
void ReturnLoans(const Entity& reader, void** buffers, int count) noexcept;
int TakeInto(const Entity& reader, void** buffers, dds_sample_info_t* infos, size_t capacity);
}  // namespace detail

/// A topic of type T in a participant.
template <TopicType T>
class Topic : public Entity {
 public:
  /// Creates (or finds, when it already exists with the same type) topic `name`.
  /// Tests pass a unique name so that concurrent runs never share data.
  /// @throws DdsError naming dds_create_topic and the topic.
  explicit Topic(const Participant& participant, std::string name = std::string(TopicTraits<T>::kName))
      : Entity(detail::CreateTopic(participant, TopicTraits<T>::Descriptor(), name), "topic '" + name + "'"),
        name_(std::move(name)) {}

  /// The topic name.
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

/// Publishes samples of T.
template <TopicType T>
class Writer : public Entity {
 public:
  /// A writer on `topic`, with the type's preset unless `qos` is given.
  /// @throws DdsError naming dds_create_writer and the topic.
  Writer(const Participant& participant, const Topic<T>& topic, const Qos& qos = MakeQos(TopicTraits<T>::kQos))
      : Entity(detail::CreateWriter(participant, topic, qos), "writer on '" + topic.name() + "'") {}

  /// Publishes `sample` (Cyclone serialises it before returning; the caller keeps it).
  /// @return false when a reliable writer's resend buffer stayed full for the preset's
  /// max blocking time: the sample was not published and should be counted as dropped.
  /// @throws DdsError naming dds_write for any other failure.
  bool Write(const T& sample) { return detail::Write(*this, &sample); }

  /// Sets the sample's send time (header.send_time_ns, or send_time_ns for types without
  /// a header) to WallClockNs(), then Write()s it: the send stamp is taken as late as possible.
  bool WriteStamped(T& sample) {
    if constexpr (requires { sample.header.send_time_ns; }) {
      sample.header.send_time_ns = WallClockNs();
    } else {
      static_assert(requires { sample.send_time_ns; }, "type has no send time field");
      sample.send_time_ns = WallClockNs();
    }
    return Write(sample);
  }

  /// Waits until at least `count` readers are matched, or `timeout` passed.
  /// @return true when matched.
  bool WaitForReaders(int count, std::chrono::milliseconds timeout) const {
    return detail::WaitForMatches(*this, true, count, timeout);
  }
  /// Readers currently matched.
  int MatchedReaders() const { return detail::MatchedCount(*this, true); }

  /// Waits until every matched reliable reader acknowledged everything written, or
  /// `timeout` passed; call before a clean exit so the last samples are not lost.
  /// @return true when all was acknowledged.
  /// @throws DdsError naming dds_wait_for_acks for failures other than the timeout.
  bool WaitForAcks(std::chrono::milliseconds timeout) const { return detail::WaitForAcks(*this, timeout); }
};

/// Receives samples of T.
template <TopicType T>
class Reader : public Entity {
 public:
  /// No limit on the samples one Take call handles.
  static constexpr size_t kAll = static_cast<size_t>(-1);

  /// A reader on `topic`, with the type's preset unless `qos` is given.
  /// @throws DdsError naming dds_create_reader and the topic.
  Reader(const Participant& participant, const Topic<T>& topic, const Qos& qos = MakeQos(TopicTraits<T>::kQos))
      : Entity(detail::CreateReader(participant, topic, qos), "reader on '" + topic.name() + "'") {}

  /// Takes up to `max_samples` samples, zero-copy: each is lent by Cyclone for the duration
  /// of the call to `fn(const T&, const dds_sample_info_t&)` (copy what you keep); the loan
  /// is returned even when `fn` throws. If `fn` is also callable as
  /// `fn(const T*, const dds_sample_info_t&)`, it gets the samples without data
  /// (instance disposed / no writers) as (nullptr, info); otherwise those are skipped.
  /// @return the number of samples with data handed to `fn`.
  /// @throws DdsError naming dds_take; whatever `fn` throws.
  template <typename Fn>
  size_t Take(Fn&& fn, size_t max_samples = kAll) {
    constexpr size_t kBatch = 16;
    size_t handed = 0, seen = 0;
    while (seen < max_samples) {
      void* buffers[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const size_t want = std::min(kBatch, max_samples - seen);
      const int n = detail::TakeLoans(*this, buffers, infos, want);
      if (n <= 0) break;
      struct LoanGuard {  // returns the loan on every exit path
        const Entity& reader;
        void** buffers;
        int n;
        ~LoanGuard() { detail::ReturnLoans(reader, buffers, n); }
      } guard{*this, buffers, n};
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          fn(*static_cast<const T*>(buffers[i]), infos[i]);
          ++handed;
        } else if constexpr (std::is_invocable_v<Fn&, const T*, const dds_sample_info_t&>) {
          fn(static_cast<const T*>(nullptr), infos[i]);
        }
      }
      seen += static_cast<size_t>(n);
      if (static_cast<size_t>(n) < want) break;
    }
    return handed;
  }

  /// Takes up to `max_samples` samples into owned copies appended to `out` (and their
  /// infos to `infos` when given); samples without data are dropped.
  /// @return the number appended.
  /// @throws DdsError naming dds_take.
  size_t TakeInto(std::vector<Owned<T>>* out, std::vector<dds_sample_info_t>* infos = nullptr,
                  size_t max_samples = kAll) {
    constexpr size_t kBatch = 16;
    size_t appended = 0, seen = 0;
    while (seen < max_samples) {
      const size_t want = std::min(kBatch, max_samples - seen);
      // Cyclone deserialises into caller memory when buffers[0] is not null; zeroed samples
      // make it allocate every sequence afresh, which Owned then frees.
      std::vector<Owned<T>> batch(want);
      void* buffers[kBatch];
      dds_sample_info_t batch_infos[kBatch];
      for (size_t i = 0; i < want; ++i) buffers[i] = batch[i].get();
      const int n = detail::TakeInto(*this, buffers, batch_infos, want);
      for (int i = 0; i < n; ++i) {
        if (!batch_infos[i].valid_data) continue;
        out->push_back(std::move(batch[i]));
        if (infos != nullptr) infos->push_back(batch_infos[i]);
        ++appended;
      }
      if (n <= 0 || static_cast<size_t>(n) < want) break;
      seen += static_cast<size_t>(n);
    }
    return appended;
  }

  /// Waits until at least `count` writers are matched, or `timeout` passed.
  /// @return true when matched.
  bool WaitForWriters(int count, std::chrono::milliseconds timeout) const {
    return detail::WaitForMatches(*this, false, count, timeout);
  }
  /// Writers currently matched.
  int MatchedWriters() const { return detail::MatchedCount(*this, false); }
};

}  // namespace tcap::dds
