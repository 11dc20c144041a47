// libFuzzer harness: the 4D-association detection text reader (see tests/fuzz/CMakeLists.txt).
#include "common/io/detection_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tcap::Camera camera("0", Eigen::Vector3d(1000, 1000, 1).asDiagonal(),
                                   Eigen::Matrix<double, 3, 4>::Identity(), 1032, 776, {});
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "0.txt");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::LoadDetections4DA(path, camera); });
  return 0;
}
