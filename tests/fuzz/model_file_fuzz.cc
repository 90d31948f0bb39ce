// libFuzzer target: model files: the header and the forest of either backend.
#include "fuzz_input.h"
#include "agpush/pipeline/model/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "model.agmodel");
  agpush::fuzz::RunParser([&] { agpush::pipeline::LoadModel(path); });
  return 0;
}
