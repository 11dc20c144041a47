// libFuzzer harness: the TF.js graph model reader (model.json and its weight shard; see
// tests/fuzz/CMakeLists.txt). Input: model.json, a NUL byte, then the shard's bytes (the
// seeds name the shard "group1-shard1of1.bin").
#include "tests/fuzz/fuzz_input.h"
#include "tools/model_import/tfjs_graph_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = tcap::fuzz::Bytes(data, size);
  const std::size_t split = bytes.find('\0');
  const std::string path = tcap::fuzz::WriteInput(bytes.substr(0, split), "model.json");
  tcap::fuzz::WriteInput(split == std::string_view::npos ? std::string_view() : bytes.substr(split + 1),
                         "group1-shard1of1.bin");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::dnn::TfjsGraphModel::Load(path); });
  return 0;
}
