#pragma once
/// @file
/// Runs a shell command for end-to-end tests, capturing its exit code,
/// stdout and stderr (the child's stderr never reaches the test's own).

#include <string>

namespace agpush::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `command` with /bin/sh in `cwd` (empty: the current directory).
CommandResult RunCommand(const std::string& command, const std::string& cwd = "");

}  // namespace agpush::test
