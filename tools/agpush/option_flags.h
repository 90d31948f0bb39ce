#pragma once
/// @file
/// The library's options fields that the CLI sets from flags, so that an
/// error about a field (base::OptionError) names what the user typed:
/// "generate: GenerateOptions::jobs must be >= 0" is shown as
/// "generate: --jobs must be >= 0".

#include <exception>
#include <string>
#include <vector>

namespace agpush::cli {

/// One field and its flag: {"GenerateOptions::jobs", "--jobs"}.
struct OptionFlag {
  std::string field;  ///< base::OptionField::Name()
  std::string flag;
};

/// Every field a subcommand's flag fills whose Validate() may still reject it.
const std::vector<OptionFlag>& OptionFlags();

/// What main prints after "agpush: error: ": an OptionError about a field in
/// OptionFlags() in the flag's name, any other error's what() as it is.
std::string ErrorMessageForUser(const std::exception& error);

}  // namespace agpush::cli
