#include "support/run_command.h"

#include "support/test_data.h"

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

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

int SpawnCommand(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

ProcessEnd WaitForProcess(int pid) {
  int status = 0;
  rusage usage{};
  ProcessEnd end;
  if (wait4(pid, &status, 0, &usage) != pid) return end;
  if (WIFEXITED(status)) end.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
  end.max_rss_kb = usage.ru_maxrss;
  return end;
}

}  // namespace agpush::test
