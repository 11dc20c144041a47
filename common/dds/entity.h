#pragma once
/// @file The RAII base of every DDS wrapper: owns one Cyclone entity handle.

#include <dds/dds.h>

#include <string>
#include <utility>

namespace tcap::dds {

/// Owns one Cyclone DDS entity (participant, topic, reader, writer, waitset, condition) and
/// deletes it on destruction. Move-only: a handle has exactly one owner.
///
/// Cyclone deletes an entity's children with it, so a child whose parent is already gone
/// gets an error from dds_delete; the destructor ignores it on purpose, because there is
/// nothing left to release and destructors must not throw. Still, declare parents first
/// (they then outlive their children) so that handles are never used after the parent died.
class Entity {
 public:
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  /// Takes over the handle; `other` becomes empty.
  Entity(Entity&& other) noexcept
      : handle_(std::exchange(other.handle_, 0)), description_(std::move(other.description_)) {}
  /// Deletes the owned entity, then takes over `other`'s.
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
      description_ = std::move(other.description_);
    }
    return *this;
  }

  /// The raw Cyclone handle, for C calls this layer does not wrap (0 when empty).
  dds_entity_t handle() const { return handle_; }
  /// What this entity is, for error messages, e.g. "reader on 'tcap_skeletons'".
  const std::string& description() const { return description_; }
  /// True while a handle is owned.
  explicit operator bool() const { return handle_ > 0; }

 protected:
  Entity() = default;
  /// Adopts `handle` (already checked to be valid) described as `description`.
  Entity(dds_entity_t handle, std::string description) : handle_(handle), description_(std::move(description)) {}
  /// Deletes the entity; protected because only the typed wrappers are meant to be owned.
  ~Entity() { Reset(); }

  /// Deletes any owned entity, then owns `handle` (already checked to be valid).
  void Adopt(dds_entity_t handle, std::string description) noexcept {
    Reset();
    handle_ = handle;
    description_ = std::move(description);
  }

  /// Deletes the entity (and, in Cyclone, its children) and leaves this empty.
  void Reset() noexcept {
    if (handle_ > 0) dds_delete(handle_);  // error ignored: see the class comment
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
  std::string description_;
};

}  // namespace tcap::dds
