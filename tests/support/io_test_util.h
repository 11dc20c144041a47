#pragma once
/// @file Helpers shared by the io_*_test.cc files: a scratch folder and an IoError check.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/io/io_error.h"

namespace tcap::testing_io {

/// A fresh folder under the system temp dir, removed with its contents on destruction, so
/// tests never see each other's files (ctest may run them in parallel).
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "tcap_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    if (info) name += std::string("_") + info->name();
    root_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// Absolute path of `relative` inside the folder.
  std::string Path(const std::string& relative) const { return (root_ / relative).string(); }
  /// Writes `content` to `relative` (creating sub-folders) and returns its path.
  std::string Write(const std::string& relative, const std::string& content) const {
    const std::filesystem::path p = root_ / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }

 private:
  std::filesystem::path root_;
};

/// Reads a whole file (test inputs are small).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Replaces the first occurrence of `from` in `text`; fails the test when absent, so a
/// corrupted fixture cannot silently test nothing.
inline std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture does not contain '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace tcap::testing_io

/// Expects `statement` to throw tcap::IoError whose message matches `matcher`.
#define EXPECT_IO_ERROR(statement, matcher)                          \
  do {                                                               \
    EXPECT_THROW(statement, ::tcap::IoError);                        \
    try {                                                            \
      statement;                                                     \
    } catch (const ::tcap::IoError& io_error_) {                     \
      EXPECT_THAT(std::string(io_error_.what()), matcher);           \
    } catch (...) {                                                  \
    }                                                                \
  } while (0)
