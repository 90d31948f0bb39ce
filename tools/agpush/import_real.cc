#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/pipeline/generation/import_real.h"

#include <iostream>

namespace agpush::cli {

int RunImportReal(const std::vector<std::string>& argv) {
  Command command("import-real",
                  "Brings human-collected pushes (camera-frame Kinect clouds, tracked fingertip, hand labels)\n"
                  "into the dataset layout; the manifest format is in README, \"Real data\".\n");
  CLI::App& app = command.app();
  std::string manifest;
  pipeline::ImportOptions options;
  bool no_depth = false;
  const CLI::Option* manifest_option = app.add_option("MANIFEST", manifest, "the manifest YAML");
  const CLI::Option* out_option = app.add_option("--out", options.out_dir, "the dataset folder");
  app.add_flag("--no-depth", no_depth, "write no depth PNGs");
  if (!command.Parse(argv)) return 0;
  if (manifest_option->count() == 0) {
    std::cout << app.help();
    return 1;
  }
  Command::Require(out_option);
  RefuseOutputOverInputs("import-real", "--out", options.out_dir, {{"MANIFEST", manifest}});
  options.write_depth = !no_depth;
  const auto s = pipeline::ImportReal(manifest, options);
  std::cerr << "agpush import-real: " << s.samples << " samples (" << s.valid << " valid) into " << options.out_dir << "\n";
  return 0;
}

}  // namespace agpush::cli
