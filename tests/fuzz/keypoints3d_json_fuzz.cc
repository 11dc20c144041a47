// libFuzzer harness: the EasyMocap keypoints3d JSON reader (see tests/fuzz/CMakeLists.txt).
#include "common/io/keypoints3d_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "000000.json");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::ReadKeypoints3D(path); });
  return 0;
}
