// libFuzzer harness: the .npz / .npy reader behind the body model files (see
// tests/fuzz/CMakeLists.txt): the zip directory, then every entry's header and data.
#include "common/body_model/npz_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "model.npz");
  tcap::fuzz::ExpectOnlyReaderErrors([&] {
    const tcap::NpzFile npz = tcap::NpzFile::Read(path);
    for (const std::string& name : npz.Names()) {
      tcap::fuzz::ExpectOnlyReaderErrors([&] { npz.Get(name); });
    }
  });
  return 0;
}
