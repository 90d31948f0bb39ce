#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/pipeline/dataset/merge.h"

#include <iostream>
#include <stdexcept>

namespace agpush::cli {

int RunMerge(const std::vector<std::string>& argv) {
  Command command("merge", "Joins the shards of one dataset into OUT, identical to an unsharded run.\n");
  std::string out;
  std::vector<std::string> shards;
  command.app().add_option("OUT", out, "the merged dataset folder");
  command.app().add_option("SHARD_DIR", shards, "the shard folders");
  if (!command.Parse(argv)) return 0;
  if (out.empty()) throw std::invalid_argument("merge: missing OUT and SHARD_DIR... (usage: agpush merge OUT SHARD_DIR...)");
  if (shards.empty()) throw std::invalid_argument("merge: no SHARD_DIR given (usage: agpush merge OUT SHARD_DIR...)");
  std::vector<InputPath> inputs;
  for (const std::string& shard : shards) inputs.push_back({"SHARD_DIR", shard, InputPath::Kind::kDataset});
  RefuseOverlappingFolders("merge", "OUT", out, inputs);
  const auto s = pipeline::MergeDatasets(out, shards);
  std::cerr << "agpush merge: " << s.samples << " samples from " << s.shards << " shards into " << out
            << "\n";
  return 0;
}

}  // namespace agpush::cli
