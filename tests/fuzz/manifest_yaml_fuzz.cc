// libFuzzer target: the import-real manifest YAML. The input lies in the scratch folder; the
// seeds name clouds and trajectories by absolute path, so real files load.
#include "fuzz_input.h"
#include "agpush/pipeline/generation/import_real.h"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string manifest = agpush::fuzz::WriteInput(data, size, "manifest.yaml");
  const std::string out = agpush::fuzz::ScratchDir() + "/imported";
  std::filesystem::remove_all(out);
  agpush::pipeline::ImportOptions options;
  options.out_dir = out;
  options.write_depth = false;
  agpush::fuzz::RunParser([&] { agpush::pipeline::ImportReal(manifest, options); });
  return 0;
}
