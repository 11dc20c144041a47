#include "common/dds/waitset.h"

#include <stdexcept>
#include <string>

#include "common/dds/error.h"

namespace tcap::dds {

ReadCondition::ReadCondition(const Entity& reader, uint32_t mask)
    : Entity(Check(dds_create_readcondition(reader.handle(), mask), "dds_create_readcondition", reader.description()),
             "read condition of " + reader.description()) {}

GuardCondition::GuardCondition(const Participant& participant)
    : Entity(Check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition",
                   participant.description()),
             "guard condition of " + participant.description()) {}

void GuardCondition::Trigger() { Check(dds_set_guardcondition(handle(), true), "dds_set_guardcondition", description()); }

void GuardCondition::Reset() { Check(dds_set_guardcondition(handle(), false), "dds_set_guardcondition", description()); }

bool GuardCondition::triggered() const {
  bool value = false;
  Check(dds_read_guardcondition(handle(), &value), "dds_read_guardcondition", description());
  return value;
}

WaitSet::WaitSet(const Participant& participant)
    : Entity(Check(dds_create_waitset(participant.handle()), "dds_create_waitset", participant.description()),
             "waitset of " + participant.description()) {}

void WaitSet::Attach(const Entity& condition, Token token) {
  Check(dds_waitset_attach(handle(), condition.handle(), static_cast<dds_attach_t>(token)), "dds_waitset_attach",
        condition.description() + " to " + description());
  ++attached_;
}

void WaitSet::Detach(const Entity& condition) {
  Check(dds_waitset_detach(handle(), condition.handle()), "dds_waitset_detach",
        condition.description() + " from " + description());
  --attached_;
}

std::vector<WaitSet::Token> WaitSet::Wait(std::chrono::nanoseconds timeout) {
  if (timeout.count() < 0 || timeout >= std::chrono::hours(24))
    throw std::invalid_argument("WaitSet::Wait: timeout must be in [0, 24 h), got " + std::to_string(timeout.count()) +
                                " ns");
  // One slot per attached condition; a condition deleted while attached is detached by
  // Cyclone, so the count is an upper bound and the buffer never overflows.
  std::vector<dds_attach_t> triggered(attached_ > 0 ? attached_ : 1);
  const dds_return_t n = Check(dds_waitset_wait(handle(), triggered.data(), triggered.size(), timeout.count()),
                               "dds_waitset_wait", description());
  std::vector<Token> tokens;
  for (dds_return_t i = 0; i < n && static_cast<size_t>(i) < triggered.size(); ++i)
    tokens.push_back(static_cast<Token>(triggered[i]));
  return tokens;
}

}  // namespace tcap::dds
