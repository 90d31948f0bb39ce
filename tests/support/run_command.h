#pragma once
/// @file
/// Runs a shell command for end-to-end tests, capturing its exit code,
/// stdout and stderr (the child's stderr never reaches the test's own).

#include <string>
#include <vector>

namespace agpush::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `command` with /bin/sh in `cwd` (empty: the current directory).
CommandResult RunCommand(const std::string& command, const std::string& cwd = "");

/// Starts `argv` (no shell) with stdout and stderr sent to /dev/null and
/// returns its pid.
int SpawnCommand(const std::vector<std::string>& argv);

struct ProcessEnd {
  int exit_code = -1;   ///< -1 when killed by a signal
  int signal = 0;
  long max_rss_kb = 0;  ///< peak resident set size of the process
};

/// Waits for a spawned process.
ProcessEnd WaitForProcess(int pid);

}  // namespace agpush::test
