#pragma once
/// @file
/// One subcommand's command line on CLI11, with agpush's wording of errors:
/// every problem is a std::invalid_argument that main prints as
/// "agpush: error: ..." with exit code 1:
///   "<command>: unknown option --bogus", "<command>: unexpected argument 'x'",
///   "<command>: --out needs a value", "missing required --descriptors".
/// `--help` prints the flags with their descriptions on stdout.

#include "agpush/base/numbers.h"
#include "agpush/pipeline/dataset/layout.h"

#include <CLI/CLI.hpp>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace agpush::cli {

class Command {
 public:
  /// `name` is the subcommand ("generate"); `description` the help's prose.
  Command(std::string name, const std::string& description);
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }

  /// Parses the arguments after the subcommand. Returns false when --help
  /// was given (the help is printed to stdout). Throws std::invalid_argument
  /// as in the file comment.
  bool Parse(const std::vector<std::string>& args);

  /// An integer flag in agpush's grammar (base::ParseInteger: decimal, no
  /// fraction or hex) within [min, max], by default T's range. Otherwise
  /// std::invalid_argument "<command>: <flag>: '<text>' is not an integer"
  /// or "... is out of range [min, max]", before the command runs. CLI11's
  /// own conversion would wrap -1 into an unsigned seed.
  template <typename T>
  CLI::Option* AddInteger(const std::string& flag, T* value, const std::string& help,
                          T min = std::numeric_limits<T>::min(), T max = std::numeric_limits<T>::max()) {
    const std::string where = name_ + ": " + flag;
    auto check = [where, min, max](std::string& text) {
      base::ParseIntegerIn<T>(text, where, min, max);
      return std::string();
    };
    return app_.add_option(flag, *value, help)->check(CLI::Validator(check, ""));
  }

  /// Throws std::invalid_argument "missing required <flag>" unless given.
  static void Require(const CLI::Option* option);

 private:
  std::string name_;
  CLI::App app_;
};

/// --layout's word: "<command>: --layout: unknown layout 'zip' (known:
/// files, tar)" otherwise.
pipeline::StorageLayout LayoutFromFlag(const std::string& command, const std::string& text);

}  // namespace agpush::cli
