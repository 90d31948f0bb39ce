#pragma once
/// @file
/// One entry point per `agpush <subcommand>`; each returns the exit code and
/// throws std::exception on bad input (main prints "agpush: error: ...").

#include "agpush/pipeline/generation/generator.h"
#include "agpush/shard_environment.h"

#include <optional>
#include <string>
#include <vector>

namespace agpush::cli {

/// What `agpush generate` was asked to do.
struct GenerateRequest {
  std::string scenario_path;
  pipeline::GenerateOptions options;  ///< shard filled in from --shard or the environment
  ShardChoice shard;
  bool profile = false;
};

/// Parses generate's arguments; nullopt when --help was given (and printed).
/// Throws std::invalid_argument naming the flag.
std::optional<GenerateRequest> ParseGenerateArgs(const std::vector<std::string>& args);

/// `agpush catalogue import` (the catalogue subcommand's one action: its
/// dispatch and usage are the subcommand table's).
int RunCatalogueImport(const std::vector<std::string>& args);
int RunCompare(const std::vector<std::string>& args);
int RunDescribe(const std::vector<std::string>& args);
int RunEvaluate(const std::vector<std::string>& args);
int RunPaper(const std::vector<std::string>& args);
int RunShow(const std::vector<std::string>& args);
int RunSweep(const std::vector<std::string>& args);
int RunGenerate(const std::vector<std::string>& args);
int RunImportReal(const std::vector<std::string>& args);
int RunInspect(const std::vector<std::string>& args);
int RunMerge(const std::vector<std::string>& args);
int RunConvert(const std::vector<std::string>& args);
int RunTrain(const std::vector<std::string>& args);
int RunPredict(const std::vector<std::string>& args);
int RunPlan(const std::vector<std::string>& args);
int RunPlanEval(const std::vector<std::string>& args);

}  // namespace agpush::cli
