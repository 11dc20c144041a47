#pragma once
/// @file SHA-256 (FIPS 180-4) of files: the model sidecar records the digest of every source
/// file so that a converted model can be traced to the exact npm files it came from.

#include <string>

namespace tcap::dnn {

/// Lower-case hex SHA-256 of `bytes`.
std::string Sha256Hex(const std::string& bytes);

/// Lower-case hex SHA-256 of the file at `path`. @throws IoError when it cannot be read.
std::string Sha256File(const std::string& path);

}  // namespace tcap::dnn
