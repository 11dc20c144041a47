#include "common/dds/error.h"

namespace tcap::dds {
namespace {

std::string Compose(std::string_view call, std::string_view entity, std::string_view what) {
  std::string m(call);
  m += '(';
  m += entity;
  m += "): ";
  m += what;
  return m;
}

}  // namespace

DdsError::DdsError(std::string_view call, std::string_view entity, dds_return_t rc)
    // dds_strretcode takes the positive or negative code; the number is kept for grepping logs.
    : std::runtime_error(Compose(call, entity, std::string(dds_strretcode(rc)) + " (rc " + std::to_string(rc) + ")")),
      rc_(rc) {}

DdsError::DdsError(std::string_view call, std::string_view entity, std::string_view detail)
    : std::runtime_error(Compose(call, entity, detail)), rc_(DDS_RETCODE_ERROR) {}

}  // namespace tcap::dds
