// libFuzzer harness: a sample of every topic the nodes read, as serialized bytes off the
// network, through the path a received sample takes: Cyclone's CDR validation and
// deserialiser (tests/common/dds/cdr_test_util.h), then dds::FromWire, which may only
// refuse the sample with MalformedSample.
//
// Cyclone 0.10.2's deserialiser reads past some samples its validation accepted (this
// harness found it in seconds: up to 80 bytes beyond a hostile calibration sample). That
// is Debian's libddsc, not tcap: Receive gives it slack to read into, and the harness
// prints such inputs (the first five, hex) and skips them instead of stopping on them,
// so the run goes on fuzzing FromWire.
//
// Input: byte 0 picks the topic (calibration, detections, skeletons, part observations,
// visibility masks, health); the rest is serialized data: the 4-byte encapsulation header
// (CDR_BE/LE or (D_)CDR2_BE/LE: byte order and XCDR version), then the CDR.
//
// Seeds: `TCAP_FUZZ_WRITE_SEEDS=DIR fuzz_dds_samples` writes the example sample of each
// topic to DIR and exits; tests/fuzz/seeds/dds_samples was made so.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/common/dds/cdr_test_util.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

namespace dds = tcap::dds;

void ReportOverRead(const std::uint8_t* data, std::size_t size, std::uint32_t read_end) {
  static int reported = 0;
  if (++reported > 5) return;
  std::string hex;
  for (std::size_t i = 0; i < size; ++i) hex += "0123456789abcdef"[data[i] >> 4], hex += "0123456789abcdef"[data[i] & 15];
  std::fprintf(stderr, "fuzz: Cyclone read %u bytes of a %zu-byte sample it had validated (libddsc defect, skipped): %s\n",
               read_end, size - 4, hex.c_str());
}

template <typename T>
void ReceiveAndConvert(const std::uint8_t* data, std::size_t size) {
  dds::Owned<T> sample;
  std::uint32_t read_end = 0;
  if (!dds::cdr::Receive(data, size, &sample, &read_end)) return;
  if (read_end > size - 4) return ReportOverRead(data, size, read_end);
  tcap::fuzz::ExpectOnlyReaderErrors<dds::MalformedSample>([&] { dds::FromWire(*sample); });
}

template <typename T>
void WriteSeed(const dds::Owned<T>& sample, int topic, const std::string& dir, const std::string& name) {
  std::vector<std::uint8_t> bytes = dds::cdr::Serialize(*sample);
  bytes.insert(bytes.begin(), static_cast<std::uint8_t>(topic));
  std::ofstream(dir + "/" + name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void WriteSeeds(const std::string& dir) {
  std::filesystem::create_directories(dir);
  WriteSeed(dds::cdr::ExampleCalibration(), 0, dir, "calibration");
  WriteSeed(dds::cdr::ExampleDetections(), 1, dir, "detections");
  WriteSeed(dds::cdr::ExampleSkeletons(), 2, dir, "skeletons");
  WriteSeed(dds::cdr::ExampleParts(), 3, dir, "parts");
  WriteSeed(dds::cdr::ExampleMask(), 4, dir, "mask");
  WriteSeed(dds::cdr::ExampleHealth(), 5, dir, "health");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("TCAP_FUZZ_WRITE_SEEDS")) {
    WriteSeeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  switch (data[0] % 6) {
    case 0: ReceiveAndConvert<tcap_CameraCalibration>(data + 1, size - 1); break;
    case 1: ReceiveAndConvert<tcap_BodyDetections>(data + 1, size - 1); break;
    case 2: ReceiveAndConvert<tcap_Skeletons>(data + 1, size - 1); break;
    case 3: ReceiveAndConvert<tcap_PartObservations>(data + 1, size - 1); break;
    case 4: ReceiveAndConvert<tcap_VisibilityMask>(data + 1, size - 1); break;
    case 5: ReceiveAndConvert<tcap_NodeHealth>(data + 1, size - 1); break;
  }
  return 0;
}
