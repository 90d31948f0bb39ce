// libFuzzer target: the object catalogue YAML (assets/objects.yaml). Mesh paths resolve beside
// the input, where there are none, so an entry fails at its mesh at the latest.
#include "fuzz_input.h"
#include "agpush/sim/catalogue.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agpush::fuzz::WriteInput(data, size, "objects.yaml");
  agpush::fuzz::RunParser([&] { agpush::sim::LoadCatalogue(path); });
  return 0;
}
