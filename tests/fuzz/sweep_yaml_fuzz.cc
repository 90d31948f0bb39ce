// libFuzzer target: sweep YAML; relative paths resolve in scenarios/sweeps/.
#include "fuzz_input.h"
#include "agpush/pipeline/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  agpush::fuzz::RunParser([&] {
    agpush::pipeline::ParseSweep(agpush::fuzz::AsText(data, size), "fuzz.yaml", AGPUSH_SOURCE_DIR "/scenarios/sweeps");
  });
  return 0;
}
