#include "fusion/export/text_file.h"

#include <fstream>

#include "common/io/io_error.h"

namespace tcap::exporter {

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(path + ": cannot open for writing (does its folder exist and is it writable?)");
  out << text;
  out.close();
  if (!out) throw IoError(path + ": write error (disk full?)");
}

}  // namespace tcap::exporter
