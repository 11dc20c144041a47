#pragma once
// Where tests find the imported models (tcap models import) and @vladmandic/human's sample
// photos (scripts/fetch_models.sh), and the skip when either is absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace tcap::testing {

// TCAP_MODEL_DIR overrides the model folder of a default build.
inline std::string ModelDir() {
  const char* env = std::getenv("TCAP_MODEL_DIR");
  return env ? env : (std::filesystem::path(TCAP_SOURCE_DIR) / "build/models").string();
}
inline std::filesystem::path Assets() {
  return std::filesystem::path(TCAP_SOURCE_DIR) / "build/npm/node_modules/@vladmandic/human/assets";
}

}  // namespace tcap::testing

#define TCAP_SKIP_WITHOUT_REAL_MODELS()                                                                    \
  do {                                                                                                     \
    if (!std::filesystem::is_directory(::tcap::testing::ModelDir()))                                       \
      GTEST_SKIP() << ::tcap::testing::ModelDir() << " absent: run tcap models import";                    \
    if (!std::filesystem::is_directory(::tcap::testing::Assets()))                                         \
      GTEST_SKIP() << ::tcap::testing::Assets() << " absent: run scripts/fetch_models.sh";                 \
  } while (0)
