#pragma once
/// @file Shared by the libFuzzer harnesses (tests/fuzz/*_fuzz.cc): hands the fuzzer's bytes
/// to a file reader and enforces the readers' error contract.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "common/io/io_error.h"

namespace tcap::fuzz {

/// A file named `name` in this process's scratch folder (under $TMPDIR), so harnesses run
/// in parallel never share one; the readers under test take paths, as in the product.
inline std::string ScratchPath(const std::string& name) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / ("tcap_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return (dir / name).string();
}

/// Writes `bytes` to ScratchPath(name) and returns the path.
inline std::string WriteInput(std::string_view bytes, const std::string& name) {
  const std::string path = ScratchPath(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

/// The fuzzer's bytes as a string view.
inline std::string_view Bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read` on hostile input. A reader's contract is to throw IoError (or the type
/// `Allowed`, e.g. a validation error of the DDS layer) for bad input; any other exception
/// escaping it is a bug (in a node it aborts), so it aborts the harness and libFuzzer
/// records the input as a crash.
template <typename Allowed = IoError, typename Read>
void ExpectOnlyReaderErrors(Read&& read) {
  try {
    read();
  } catch (const IoError&) {
  } catch (const Allowed&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception other than the reader's error escaped: %s\n", e.what());
    std::abort();
  }
}

}  // namespace tcap::fuzz
