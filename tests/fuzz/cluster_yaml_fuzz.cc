// libFuzzer harness: LoadClusterConfig on a cluster YAML file (see tests/fuzz/CMakeLists.txt);
// seeds: the shipped configs (orchestration/configs).
#include "orchestration/cluster/cluster_config.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tcap::fuzz::WriteInput(tcap::fuzz::Bytes(data, size), "cluster.yaml");
  tcap::fuzz::ExpectOnlyReaderErrors([&] { tcap::LoadClusterConfig(path); });
  return 0;
}
