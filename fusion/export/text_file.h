#pragma once
/// @file Writing an export's text (or bytes: .glb, .fbx) to its file.

#include <string>

namespace tcap::exporter {

/// Writes `text` to `path`, replacing it.
/// @throws IoError naming the file when it cannot be opened or written.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace tcap::exporter
