#include "common/dds/participant.h"

#include <map>
#include <mutex>

#include "common/dds/config.h"
#include "common/dds/error.h"
#include "common/dds/qos.h"
#include "common/dds/security.h"

namespace tcap::dds {
namespace {

// The explicitly created domains of this process. Cyclone refuses a second
// dds_create_domain for an id, so participants that ask for the same (id, config) share one
// domain entity, which is deleted when its last participant goes.
struct DomainSlot {
  std::string config;  // resolved XML
  dds_entity_t domain = 0;
  int users = 0;
};

std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

std::map<dds_domainid_t, DomainSlot>& Registry() {
  static std::map<dds_domainid_t, DomainSlot> r;
  return r;
}

std::string DomainName(dds_domainid_t id) { return "domain " + std::to_string(id); }

void AcquireDomain(dds_domainid_t id, const std::string& xml) {
  std::lock_guard lock(RegistryMutex());
  auto& registry = Registry();
  if (auto it = registry.find(id); it != registry.end()) {
    if (it->second.config != xml)
      throw DdsError("dds_create_domain", DomainName(id),
                     "this process already uses the domain with a different configuration; use one config per domain id");
    ++it->second.users;
    return;
  }
  const dds_entity_t domain = dds_create_domain(id, xml.c_str());
  if (domain == DDS_RETCODE_PRECONDITION_NOT_MET)
    throw DdsError("dds_create_domain", DomainName(id),
                   "the domain already exists in this process (created implicitly, without a config, by an earlier "
                   "participant); give every participant of this domain id the same config");
  Check(domain, "dds_create_domain", DomainName(id));
  registry[id] = DomainSlot{xml, domain, 1};
}

void ReleaseDomain(dds_domainid_t id) noexcept {
  std::lock_guard lock(RegistryMutex());
  auto& registry = Registry();
  auto it = registry.find(id);
  if (it == registry.end()) return;
  if (--it->second.users == 0) {
    dds_delete(it->second.domain);
    registry.erase(it);
  }
}

dds_entity_t CreateParticipant(dds_domainid_t id, const std::string& security) {
  if (security.empty())
    return Check(dds_create_participant(id, nullptr, nullptr), "dds_create_participant", DomainName(id));
  Qos qos;
  AddSecurityProperties(LoadSecurityFiles(security), &qos);
  const dds_entity_t p = dds_create_participant(id, qos.get(), nullptr);
  if (p < 0)
    throw DdsError("dds_create_participant", DomainName(id) + " with security '" + security + "'",
                   std::string(dds_strretcode(p)) +
                       ": Cyclone refused the identity or the permissions (its log line above says which; e.g. a "
                       "certificate not signed by identity_ca.pem, a permissions grant for another subject or "
                       "domain, or expired validity)");
  return p;
}

}  // namespace

Participant::Participant(const ParticipantOptions& options) : domain_id_(options.domain_id) {
  if (options.domain_id == DDS_DOMAIN_DEFAULT)
    throw DdsError("dds_create_participant", DomainName(options.domain_id),
                   "DDS_DOMAIN_DEFAULT is not accepted: name the domain id explicitly");
  if (!options.config.empty()) {
    AcquireDomain(domain_id_, ResolveConfig(options.config));
    holds_domain_ = true;
  }
  try {
    Adopt(CreateParticipant(domain_id_, options.security), "participant of " + DomainName(domain_id_));
  } catch (...) {
    if (holds_domain_) ReleaseDomain(domain_id_);
    holds_domain_ = false;
    throw;
  }
}

Participant::Participant(dds_domainid_t domain_id, std::string config)
    : Participant(ParticipantOptions{domain_id, std::move(config), {}}) {}

Participant::~Participant() { Release(); }

Participant::Participant(Participant&& other) noexcept
    : Entity(std::move(other)), domain_id_(other.domain_id_), holds_domain_(std::exchange(other.holds_domain_, false)) {}

Participant& Participant::operator=(Participant&& other) noexcept {
  if (this != &other) {
    Release();
    static_cast<Entity&>(*this) = std::move(static_cast<Entity&>(other));
    domain_id_ = other.domain_id_;
    holds_domain_ = std::exchange(other.holds_domain_, false);
  }
  return *this;
}

void Participant::Release() noexcept {
  // The participant goes first: deleting the domain would delete it anyway, but then the
  // participant's own handle would dangle for the time in between.
  Reset();
  if (holds_domain_) ReleaseDomain(domain_id_);
  holds_domain_ = false;
}

}  // namespace tcap::dds
