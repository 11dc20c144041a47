#pragma once
/// @file A DDS domain participant, optionally with its own Cyclone XML configuration.

#include <dds/dds.h>

#include <string>

#include "common/dds/entity.h"

namespace tcap::dds {

/// How to join a domain.
struct ParticipantOptions {
  /// DDS domain id. With Cyclone's default port mapping ids above 232 do not fit in the
  /// UDP port range and are rejected.
  dds_domainid_t domain_id = 0;
  /// The Cyclone configuration of the domain:
  /// - empty: Cyclone's own rule applies, i.e. the CYCLONEDDS_URI environment variable
  ///   (a file:// URI or inline XML) or, when it is unset, Cyclone's built-in defaults
  ///   (multicast discovery on the default interface);
  /// - text starting with '<': inline XML (e.g. LoopbackConfigXml() from config.h);
  /// - anything else: a path (optionally `file://...`) of an XML file, read by ResolveConfig,
  ///   which also fills the peer-list placeholder of lan-unicast.xml.
  /// A non-empty config replaces CYCLONEDDS_URI for this domain.
  std::string config;
  /// DDS Security: a node folder written by `tcap security init` (common/dds/security.h),
  /// whose identity, governance and permissions the participant uses. Empty: no security.
  std::string security;
};

/// A domain participant: the root of every other entity. With a config it creates the
/// domain explicitly (dds_create_domain) so the process uses exactly that configuration.
///
/// Cyclone allows one domain instance per id in a process. Participants of the same id and
/// the same config share it (reference counted here); asking for a different config for an
/// id that is in use, or for a config after Cyclone already created the domain implicitly,
/// throws instead of silently using the other configuration.
class Participant : public Entity {
 public:
  /// Joins `options.domain_id` with `options.config`, secured with `options.security`.
  /// @throws DdsError naming dds_create_domain / dds_create_participant and the domain id
  /// (invalid id, unreadable or invalid config, config conflict), or naming the security
  /// file that is missing or whose signature does not verify (LoadSecurityFiles).
  explicit Participant(const ParticipantOptions& options);
  /// Shorthand for Participant(ParticipantOptions{domain_id, config}).
  explicit Participant(dds_domainid_t domain_id, std::string config = {});
  /// Deletes the participant and all entities created from it, then releases the domain.
  ~Participant();
  /// Moves ownership of the participant and of its domain reference.
  Participant(Participant&& other) noexcept;
  /// Releases this participant's entity and domain reference, then takes over `other`'s.
  Participant& operator=(Participant&& other) noexcept;

  /// The domain id joined.
  dds_domainid_t domain_id() const { return domain_id_; }

 private:
  void Release() noexcept;

  dds_domainid_t domain_id_ = 0;
  bool holds_domain_ = false;  // true when this participant counts in the domain registry
};

}  // namespace tcap::dds
