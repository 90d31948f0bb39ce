#include "support/run_command.h"

#include "support/test_data.h"

#include <stdlib.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace agpush::test {
namespace {
std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

CommandResult RunCommand(const std::string& command, const std::string& cwd) {
  // Not MakeScratchDir(): that would wipe the test's own scratch files.
  std::string pattern = (std::filesystem::temp_directory_path() / "agpush-cmd-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) return {};
  const std::string dir = pattern;
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  std::string full = "(" + command + ") >" + out + " 2>" + err;
  if (!cwd.empty()) full = "cd '" + cwd + "' && " + full;
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace agpush::test
