// libFuzzer harness: the OpenPose *_keypoints.json reader (see tests/fuzz/CMakeLists.txt).
#include "common/io/detection_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "000000_keypoints.json");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::LoadOpenPoseJson(path, tcap::Body25Layout()); });
  return 0;
}
