// libFuzzer target: cameras.csv, the per-sample pinholes of imported datasets.
#include "fuzz_input.h"
#include "agpush/pipeline/dataset/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  agpush::fuzz::RunParser([&] { agpush::pipeline::ParseCamerasCsv(agpush::fuzz::AsText(data, size), "cameras.csv"); });
  return 0;
}
