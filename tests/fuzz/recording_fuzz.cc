// libFuzzer harness: the recording reader, the index or the scan and then every accessor
// that decodes samples (see tests/fuzz/CMakeLists.txt).
#include "common/recording/recording_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "run.tcaprec");
  tcap::fuzz::ExpectOnlyReaderErrors([&] {
    const tcap::RecordingReader reader(path);
    if (!reader.has_header()) return;
    tcap::fuzz::ExpectOnlyReaderErrors([&] { reader.Samples(); });
    tcap::fuzz::ExpectOnlyReaderErrors([&] { reader.DetectionsByFrame(); });
    tcap::fuzz::ExpectOnlyReaderErrors([&] { reader.Skeletons(); });
    tcap::fuzz::ExpectOnlyReaderErrors([&] { reader.PartsByFrame(); });
  });
  return 0;
}
