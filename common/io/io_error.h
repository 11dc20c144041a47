#pragma once
/// @file The single exception type of the dataset readers and writers.

#include <stdexcept>
#include <string>

namespace tcap {

/// Thrown by every reader and writer in common/io. The message always names the file and,
/// where the format has lines, the line (`file:line: ...`), otherwise the field; it says
/// what was found and what was expected, so a user can fix the file without a debugger.
class IoError : public std::runtime_error {
 public:
  /// @param message the complete, user-facing description (file, line or field, found, expected).
  explicit IoError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tcap
