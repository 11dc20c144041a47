// libFuzzer harness: a BodyDetections sample as it comes off the wire, every field from the
// fuzzer's bytes (header, layout name, sequence lengths, numbers), through dds::FromWire
// and, when that accepts it, the fusion node's frame assembly with its frame-id guard (one
// assembler per layout lives across inputs, so sequences of ids are exercised). FromWire
// may only refuse a sample with MalformedSample; what it accepts must assemble.
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "common/dds/convert.h"
#include "common/skeleton/layout.h"
#include "fusion/assembly/frame_assembler.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

/// Takes values off the front of the fuzzer's bytes (zeros once they run out).
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  T Next() {
    T value{};
    const std::size_t n = std::min(sizeof(T), size_ - at_);
    std::memcpy(&value, data_ + at_, n);
    at_ += n;
    return value;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

/// The sample's storage: the wire struct points into these vectors.
struct WireSample {
  tcap_BodyDetections sample{};
  std::vector<tcap_JointCandidates> joints;
  std::vector<std::vector<tcap_Candidate>> candidates;
  std::vector<std::vector<float>> taus;
  std::vector<tcap_PafMatrix> pafs;
  std::vector<std::vector<float>> paf_values;
};

template <typename Seq, typename T>
void Point(Seq* seq, std::vector<T>& items) {
  seq->_length = seq->_maximum = static_cast<std::uint32_t>(items.size());
  seq->_buffer = items.empty() ? nullptr : items.data();
  seq->_release = false;
}

void FillCandidates(ByteReader& in, WireSample& w) {
  w.joints.resize(in.Next<std::uint8_t>() % 32);
  w.candidates.resize(w.joints.size());
  for (std::size_t j = 0; j < w.joints.size(); ++j) {
    w.candidates[j].resize(in.Next<std::uint8_t>() % 4);
    for (tcap_Candidate& c : w.candidates[j]) {
      c = tcap_Candidate{in.Next<float>(), in.Next<float>(), in.Next<float>(), {}};
      w.taus.emplace_back(in.Next<std::uint8_t>() % 3);
      for (float& t : w.taus.back()) t = in.Next<float>();
      Point(&c.tau, w.taus.back());
    }
    Point(&w.joints[j].candidates, w.candidates[j]);
  }
  Point(&w.sample.joints, w.joints);
}

void FillPafs(ByteReader& in, WireSample& w) {
  w.pafs.resize(in.Next<std::uint8_t>() % 32);
  w.paf_values.resize(w.pafs.size());
  for (std::size_t k = 0; k < w.pafs.size(); ++k) {
    w.pafs[k].rows = in.Next<std::uint8_t>() % 5;
    w.pafs[k].cols = in.Next<std::uint8_t>() % 5;
    w.paf_values[k].resize(in.Next<std::uint8_t>() % 26);
    for (float& v : w.paf_values[k]) v = in.Next<float>();
    Point(&w.pafs[k].values, w.paf_values[k]);
  }
  Point(&w.sample.pafs, w.pafs);
}

tcap::FrameAssembler& AssemblerFor(const tcap::SkeletonLayout& layout) {
  static std::map<std::string, std::unique_ptr<tcap::FrameAssembler>> assemblers;
  auto& a = assemblers[layout.name];
  if (!a) {
    tcap::FrameAssemblerOptions options;
    options.camera_count = 4;
    a = std::make_unique<tcap::FrameAssembler>(options, layout);
  }
  return *a;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  WireSample w;
  w.sample.header.camera_id = in.Next<std::int8_t>();
  w.sample.header.frame_id = in.Next<std::uint64_t>();
  static const char* const kLayouts[] = {"BODY25", "COCO17", "SHELF15", "BODY26"};
  std::strncpy(w.sample.layout, kLayouts[in.Next<std::uint8_t>() % 4], sizeof(w.sample.layout) - 1);
  FillCandidates(in, w);
  FillPafs(in, w);
  tcap::fuzz::ExpectOnlyReaderErrors<tcap::dds::MalformedSample>([&] {
    tcap::dds::DetectionsMessage m = tcap::dds::FromWire(w.sample);
    tcap::FrameAssembler& assembler = AssemblerFor(*tcap::FindLayout(m.layout));
    const auto now = tcap::FrameAssembler::Clock::now();
    assembler.Add(m.header.camera_id, static_cast<std::int64_t>(m.header.frame_id), std::move(m.view), now);
    assembler.Poll(now);
  });
  return 0;
}
