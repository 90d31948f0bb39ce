#include "agpush/option_flags.h"
#include "agpush/subcommand_table.h"

#include <malloc.h>

#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

// glibc serves blocks above its mmap threshold with fresh mappings and hands
// freed memory back to the kernel, so a block allocated and freed again and
// again is page-faulted in again each time. Both are per sample here (depth
// images and clouds of 1–5 MB) and per mesh: assimp's OBJ reader allocates
// and fills a 16 MB stream buffer for every file. Keeping blocks up to 32 MB
// in the heap and 64 MB of free memory before trimming cut mesh loading on
// scenarios/random.yaml from 0.44 to 0.33 s; the heap stays bounded by the
// largest working set, whatever the sample count.
void KeepLargeBlocks() {
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 64 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = agpush::cli;
  KeepLargeBlocks();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << cli::Usage();
    return argc < 2 ? 1 : 0;
  }
  const cli::Subcommand* command = cli::FindSubcommand(argv[1]);
  if (command == nullptr) {
    std::cerr << "agpush: error: unknown subcommand '" << argv[1] << "'\n" << cli::Usage();
    return 1;
  }
  // A file-size limit (ulimit -f, a full quota) must surface as a write error
  // naming the file, not kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return cli::Dispatch(*command, std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "agpush: error: " << cli::ErrorMessageForUser(e) << "\n";
    return 1;
  }
}
