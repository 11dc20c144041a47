// libFuzzer harness: LoadCalibration on a .xml file (see tests/fuzz/CMakeLists.txt).
#include "common/io/calibration_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "calibration.xml");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::LoadCalibration(path); });
  return 0;
}
