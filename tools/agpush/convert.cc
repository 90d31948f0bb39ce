#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/pipeline/dataset/convert.h"

#include <iostream>

namespace agpush::cli {

int RunConvert(const std::vector<std::string>& argv) {
  Command command("convert",
                  "Writes the dataset DIR into OUT in the other storage layout (files or tar), byte for byte.\n");
  std::string dir, out, layout;
  const CLI::Option* dir_option = command.app().add_option("DIR", dir, "a complete, unsharded dataset folder");
  const CLI::Option* layout_option =
      command.app().add_option("--layout", layout, "files (one file per sample file) or tar (packs of 1000 samples)");
  const CLI::Option* out_option = command.app().add_option("--out", out, "the new dataset folder");
  std::int64_t pack_size = pipeline::kSamplesPerPack;
  command.AddInteger("--pack-size", &pack_size, "samples per pack with --layout tar (default 1000)", std::int64_t{1},
                     std::int64_t{pipeline::kMaxSamplesPerPack});
  if (!command.Parse(argv)) return 0;
  Command::Require(dir_option);
  Command::Require(layout_option);
  Command::Require(out_option);
  const pipeline::StorageLayout to = LayoutFromFlag("convert", layout);
  RefuseOverlappingFolders("convert", "--out", out, {{"DIR", dir, InputPath::Kind::kDataset}});
  const auto s = pipeline::ConvertDataset(dir, to, out, pack_size);
  std::cerr << "agpush convert: " << s.samples << " samples (" << s.files << " files) into " << out << " ("
            << pipeline::ToString(to) << " layout)\n";
  return 0;
}

}  // namespace agpush::cli
