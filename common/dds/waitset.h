#pragma once
/// @file Waiting for data without blocking forever: waitsets, read conditions and guard
/// conditions (the latter to wake a waiting thread for shutdown).

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "common/dds/entity.h"
#include "common/dds/participant.h"

namespace tcap::dds {

/// Triggers while its reader holds samples in the given states (DDS_ANY_STATE by default,
/// i.e. "there is something to take").
class ReadCondition : public Entity {
 public:
  /// @param reader any Reader<T>.
  /// @param mask sample/view/instance state mask (DDS_*_STATE bits).
  /// @throws DdsError naming dds_create_readcondition and the reader.
  explicit ReadCondition(const Entity& reader, uint32_t mask = DDS_ANY_STATE);
};

/// A condition the application triggers itself; attached to a waitset it wakes Wait()
/// immediately, e.g. from a signal handler thread or a supervisor that stops the node.
class GuardCondition : public Entity {
 public:
  /// @throws DdsError naming dds_create_guardcondition.
  explicit GuardCondition(const Participant& participant);
  /// Sets the condition: waitsets it is attached to wake up (thread-safe).
  /// @throws DdsError naming dds_set_guardcondition.
  void Trigger();
  /// Clears the condition.
  /// @throws DdsError naming dds_set_guardcondition.
  void Reset();
  /// Whether the condition is set.
  /// @throws DdsError naming dds_read_guardcondition.
  bool triggered() const;
};

/// Waits on several conditions at once, always with a finite timeout.
class WaitSet : public Entity {
 public:
  /// Identifies an attached condition in Wait()'s result.
  using Token = uintptr_t;

  /// @throws DdsError naming dds_create_waitset.
  explicit WaitSet(const Participant& participant);

  /// Attaches a condition (ReadCondition, GuardCondition) or an entity whose status
  /// condition should wake the waitset; `token` is what Wait() reports for it.
  /// The condition must stay alive while attached (or be detached first).
  /// @throws DdsError naming dds_waitset_attach (e.g. attached twice, or deleted).
  void Attach(const Entity& condition, Token token);
  /// Detaches a condition.
  /// @throws DdsError naming dds_waitset_detach when it is not attached.
  void Detach(const Entity& condition);

  /// Blocks until at least one attached condition triggers or `timeout` passes.
  /// @return the tokens of the triggered conditions; empty on timeout.
  /// @throws std::invalid_argument for a negative timeout or one of a day or more (nothing
  /// in tcap may wait forever); DdsError naming dds_waitset_wait.
  std::vector<Token> Wait(std::chrono::nanoseconds timeout);

 private:
  size_t attached_ = 0;
};

}  // namespace tcap::dds
