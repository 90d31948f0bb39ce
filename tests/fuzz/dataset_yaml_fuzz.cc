// libFuzzer target: dataset.yaml.
#include "fuzz_input.h"
#include "agpush/pipeline/dataset/meta.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "dataset.yaml");
  agpush::fuzz::RunParser([&] { agpush::pipeline::ReadDatasetMeta(path); });
  return 0;
}
