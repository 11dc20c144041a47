#pragma once
/// @file The one exception type of the DDS layer, and the check that produces it.

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace tcap::dds {

/// Thrown for every failed Cyclone DDS call. The message names the C call, the entity it
/// acted on and Cyclone's own description of the return code, e.g.
/// `dds_create_reader(topic 'tcap_skeletons'): Bad Parameter (rc -3)`, so a log line
/// is enough to see what went wrong without a debugger.
class DdsError : public std::runtime_error {
 public:
  /// @param call the C API function that failed, e.g. "dds_create_writer".
  /// @param entity what it acted on, e.g. "topic 'tcap_skeletons'" or "domain 7".
  /// @param rc the negative DDS return code.
  DdsError(std::string_view call, std::string_view entity, dds_return_t rc);
  /// For failures that have no DDS return code (e.g. a config file that cannot be read).
  /// @param detail the complete description of the problem.
  DdsError(std::string_view call, std::string_view entity, std::string_view detail);

  /// The DDS return code (DDS_RETCODE_*), or DDS_RETCODE_ERROR for the detail-only form.
  dds_return_t rc() const { return rc_; }

 private:
  dds_return_t rc_;
};

/// Returns `rc` when it is a handle or success (>= 0); throws DdsError naming `call` and
/// `entity` otherwise. Used around every C call whose failure is a programming or setup error.
/// @throws DdsError when rc < 0.
inline dds_return_t Check(dds_return_t rc, std::string_view call, std::string_view entity) {
  if (rc < 0) throw DdsError(call, entity, rc);
  return rc;
}

}  // namespace tcap::dds
