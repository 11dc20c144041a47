// libFuzzer harness: the Shelf ground-truth text reader (see tests/fuzz/CMakeLists.txt).
#include "eval/shelf_gt_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "gt.txt");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::LoadShelfGroundTruth(path); });
  return 0;
}
