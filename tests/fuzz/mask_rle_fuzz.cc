// libFuzzer harness: the visibility-mask run-length decoder of the DDS layer (see
// tests/fuzz/CMakeLists.txt). Input: 2 bytes of expected label count (little-endian, in
// units of 16 labels), then the RLE bytes.
#include "common/dds/convert.h"
#include "common/dds/sequence.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t expected = 16 * (data[0] | (std::size_t{data[1]} << 8));
  tcap::fuzz::ExpectOnlyReaderErrors<tcap::dds::MalformedSample>(
      [&] { tcap::dds::DecodeMaskRle(data + 2, size - 2, expected, "VisibilityMask"); });
  return 0;
}
