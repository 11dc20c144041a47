#include "common/io/io_util.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "common/io/io_error.h"

namespace tcap::detail {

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
