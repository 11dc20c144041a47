#pragma once
/// @file The viewer page's own files (fusion/viewer/web/), built into the binary at build
/// time (CMakeLists.txt generates web_assets.cc) so that a node needs no source tree.

#include <string_view>

namespace tcap::viewer {

/// A built-in file: its content and MIME type.
struct WebAsset {
  std::string_view content;
  std::string_view mime;
};

/// The built-in file served at `uri` ("/" is "/index.html"); nullptr for none.
const WebAsset* FindWebAsset(std::string_view uri);

}  // namespace tcap::viewer
