// libFuzzer target: the object pose trajectory CSV (poses/<id>.csv).
#include "fuzz_input.h"
#include "agpush/pipeline/dataset/poses_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  agpush::fuzz::RunParser([&] { agpush::pipeline::ParsePosesCsv(agpush::fuzz::AsText(data, size), "fuzz.csv"); });
  return 0;
}
