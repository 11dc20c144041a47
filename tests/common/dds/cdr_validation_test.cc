// Serialized samples of every topic a node reads, as a writer sends them, through
// Cyclone's validation and deserialiser (cdr_test_util.h, the path of the dds_samples fuzz
// harness): a valid sample comes through whole, and no truncated sample, nor one with a
// byte set to 0xff (lengths and counts become huge), is accepted and then read past its
// end. (Subtler corruptions can be: the fuzzer finds them in Debian's Cyclone 0.10.2; see
// tests/fuzz/dds_samples_fuzz.cc.)
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "tests/common/dds/cdr_test_util.h"

namespace tcap::dds {
namespace {

/// Why `bytes` break the contract, or "" when they keep it: refused by the validation, or
/// accepted and read within their own length.
template <TopicType T>
std::string ReadPastEnd(const std::vector<uint8_t>& bytes) {
  Owned<T> sample;
  uint32_t read_end = 0;
  if (!cdr::Receive(bytes.data(), bytes.size(), &sample, &read_end)) return "";
  if (read_end <= bytes.size() - 4) return "";
  return "accepted " + std::to_string(bytes.size()) + " bytes and read to byte " + std::to_string(read_end + 4);
}

/// Every prefix of the serialized example, and the example with each byte in turn set to
/// 0xff (lengths and counts become huge): none may be read past its end.
template <TopicType T>
void ExpectNoReadPastEnd(const Owned<T>& example, const char* name) {
  const std::vector<uint8_t> whole = cdr::Serialize(*example);
  for (size_t length = 5; length < whole.size(); ++length) {
    const std::vector<uint8_t> prefix(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(length));
    EXPECT_EQ(ReadPastEnd<T>(prefix), "") << name << ", first " << length << " bytes";
  }
  for (size_t at = 4; at < whole.size(); ++at) {
    std::vector<uint8_t> corrupt = whole;
    corrupt[at] = 0xff;
    EXPECT_EQ(ReadPastEnd<T>(corrupt), "") << name << ", byte " << at << " = 0xff";
  }
}

/// The example, serialized and received, converts back to the message it came from.
template <TopicType T>
void ExpectRoundTrip(const Owned<T>& example, const char* name) {
  const std::vector<uint8_t> bytes = cdr::Serialize(*example);
  Owned<T> received;
  uint32_t read_end = 0;
  ASSERT_TRUE(cdr::Receive(bytes.data(), bytes.size(), &received, &read_end)) << name;
  EXPECT_EQ(read_end, bytes.size() - 4) << name;
  EXPECT_EQ(cdr::Serialize(*received), bytes) << name;
  EXPECT_NO_THROW(FromWire(*received)) << name;
}

TEST(CdrValidation, EveryTopicComesThroughWhole) {
  ExpectRoundTrip(cdr::ExampleCalibration(), "calibration");
  ExpectRoundTrip(cdr::ExampleDetections(), "detections");
  ExpectRoundTrip(cdr::ExampleSkeletons(), "skeletons");
  ExpectRoundTrip(cdr::ExampleParts(), "parts");
  ExpectRoundTrip(cdr::ExampleMask(), "mask");
  ExpectRoundTrip(cdr::ExampleHealth(), "health");
}

TEST(CdrValidation, NoTruncatedOrCorruptedSampleIsReadPastItsEnd) {
  ExpectNoReadPastEnd(cdr::ExampleCalibration(), "calibration");
  ExpectNoReadPastEnd(cdr::ExampleDetections(), "detections");
  ExpectNoReadPastEnd(cdr::ExampleSkeletons(), "skeletons");
  ExpectNoReadPastEnd(cdr::ExampleParts(), "parts");
  ExpectNoReadPastEnd(cdr::ExampleMask(), "mask");
  ExpectNoReadPastEnd(cdr::ExampleHealth(), "health");
}

}  // namespace
}  // namespace tcap::dds
