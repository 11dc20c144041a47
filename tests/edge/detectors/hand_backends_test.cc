#include "edge/detectors/hand_backends.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace tcap {
namespace {

std::string Reason(const HandBackendOptions& o) {
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HandBackendOptions, NamesTheBadField) {
  HandBackendOptions o;
  EXPECT_NE(Reason(o).find("HandBackendOptions.model_dir"), std::string::npos);
  o.model_dir = "build/models";
  EXPECT_EQ(Reason(o), "");
  o.hands = "medium";
  EXPECT_NE(Reason(o).find("HandBackendOptions.hands"), std::string::npos);
  o.hands = "lite";
  o.min_side_probability = 0.7;
  EXPECT_NE(Reason(o).find("min_side_probability"), std::string::npos);
}

TEST(HandBackends, AMissingModelFolderIsNamed) {
  HandBackendOptions o;
  o.model_dir = "/nonexistent/tcap-models";
  try {
    HandBackends backends(o);
    ADD_FAILURE() << "a missing model folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/tcap-models"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tcap
