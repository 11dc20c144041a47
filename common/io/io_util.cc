#include "common/io/io_util.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "common/io/io_error.h"

namespace tcap::detail {

void RequireRegularFile(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw IoError(path + ": cannot open the " + what + " (does it exist?)");
  if (std::filesystem::is_directory(st)) throw IoError(path + ": is a folder, expected a " + what);
  if (!std::filesystem::is_regular_file(st)) {
    throw IoError(path + ": is not a regular file (a device or pipe), expected a " + what);
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw IoError(path + ": cannot read the size of the " + what + ": " + ec.message());
  if (size > max_bytes) {
    throw IoError(path + ": the " + what + " has " + std::to_string(size) + " bytes, more than the limit of " +
                  std::to_string(max_bytes >> 20) + " MiB for this kind of file (is it the right file?)");
  }
}

void CreateParentFolder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw IoError(path + ": cannot create the folder " + parent.string() + ": " + ec.message());
}

std::string Lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

void SortByName(std::vector<Camera>* cameras) {
  std::sort(cameras->begin(), cameras->end(), [](const Camera& a, const Camera& b) { return a.name() < b.name(); });
}

}  // namespace tcap::detail
