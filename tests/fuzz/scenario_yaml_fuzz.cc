// libFuzzer target: scenario YAML; relative paths resolve in scenarios/, so the real catalogue and meshes load.
#include "fuzz_input.h"
#include "agpush/pipeline/generation/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  agpush::fuzz::RunParser([&] {
    agpush::pipeline::ParseScenario(agpush::fuzz::AsText(data, size), "fuzz.yaml", AGPUSH_SOURCE_DIR "/scenarios");
  });
  return 0;
}
