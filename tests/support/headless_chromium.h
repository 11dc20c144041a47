#pragma once
/// @file Test support: the 3D web viewer's page (fusion/viewer/web) opened by headless
/// Chromium (Debian's `chromium`, a test-only package of scripts/setup.sh). WebGL comes from
/// SwiftShader (no GPU); --virtual-time-budget runs the page for that long of its own time,
/// then --dump-dom prints the DOM and --screenshot writes a PNG. The page records what it
/// drew in <body data-people data-frame data-frames-drawn>.

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

namespace tcap::unit {

/// Whether `chromium` is on the PATH.
inline bool HasChromium() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

/// Opens `url` for `budget_ms` of page time; returns the DOM and writes `screenshot`. The
/// profile lives in `profile_dir` (not the user's home).
inline std::string OpenInChromium(const std::string& url, const std::filesystem::path& screenshot,
                                  const std::filesystem::path& profile_dir, int budget_ms = 4000) {
  const std::string command =
      "timeout 180 chromium --headless=new --no-sandbox --disable-gpu --enable-unsafe-swiftshader "
      "--use-angle=swiftshader --window-size=1280,800 --user-data-dir=" + profile_dir.string() +
      " --virtual-time-budget=" + std::to_string(budget_ms) + " --dump-dom --screenshot=" + screenshot.string() +
      " " + url + " 2>/dev/null";
  std::string dom;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) dom.append(buffer, n);
    pclose(pipe);
  }
  return dom;
}

/// The integer attribute data-`name` of the DOM's <body>, or -1000 when absent.
inline int BodyAttribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex("<body[^>]*data-" + name + "=\"(-?[0-9]+)\""))) return -1000;
  return std::stoi(m[1]);
}

}  // namespace tcap::unit
