#pragma once
/// @file
/// The one list of `agpush` subcommands: main dispatches through it and
/// `agpush --help` lists it, so a subcommand cannot be runnable but
/// unlisted, or listed but unknown.

#include <string>
#include <vector>

namespace agpush::cli {

using RunFunction = int (*)(const std::vector<std::string>& args);

/// One `agpush <name>`, or one action of a subcommand (`agpush catalogue import`).
struct Subcommand {
  std::string name;
  std::string summary;  ///< its line in the usage
  RunFunction run = nullptr;  ///< null when an action is chosen from `actions`
  /// Actions and, for their usage, the synopsis after "usage: agpush ".
  std::vector<Subcommand> actions;
  std::string actions_synopsis;
  std::vector<std::string> aliases;  ///< other words that run it ("--version")
  bool after_gap = false;            ///< listed after a blank line
};

/// Every subcommand, in the order of `agpush --help`.
const std::vector<Subcommand>& Subcommands();

/// The subcommand `word` names (its name or an alias); null if none.
const Subcommand* FindSubcommand(const std::string& word);

/// `agpush --help`: the subcommands with their summaries.
std::string Usage();

/// `agpush <name> --help` of a subcommand with actions.
std::string ActionsUsage(const Subcommand& command);

/// Runs `command` on the arguments after its name: its action's when it has
/// actions (printing its usage for none or --help, as Run functions do).
/// Throws std::invalid_argument "<name>: unknown action 'x' (known: ...)".
int Dispatch(const Subcommand& command, const std::vector<std::string>& args);

}  // namespace agpush::cli
