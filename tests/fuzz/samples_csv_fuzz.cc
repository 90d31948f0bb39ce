// libFuzzer target: samples.csv, header and rows.
#include "fuzz_input.h"
#include "agpush/pipeline/dataset/samples_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "samples.csv");
  agpush::fuzz::RunParser([&] { agpush::pipeline::ReadSamplesCsv(path); });
  return 0;
}
