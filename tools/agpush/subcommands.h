#pragma once
/// @file
/// One entry point per `agpush <subcommand>`; each returns the exit code and
/// throws std::exception on bad input (main prints "agpush: error: ...").

#include <string>
#include <vector>

namespace agpush::cli {

int RunCompare(const std::vector<std::string>& args);
int RunDescribe(const std::vector<std::string>& args);
int RunEvaluate(const std::vector<std::string>& args);
int RunPaper(const std::vector<std::string>& args);
int RunSweep(const std::vector<std::string>& args);
int RunGenerate(const std::vector<std::string>& args);
int RunImportReal(const std::vector<std::string>& args);
int RunInspect(const std::vector<std::string>& args);
int RunMerge(const std::vector<std::string>& args);

}  // namespace agpush::cli
