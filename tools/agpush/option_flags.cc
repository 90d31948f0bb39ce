#include "agpush/option_flags.h"

#include "agpush/base/option_error.h"

#include <utility>

namespace agpush::cli {
namespace {

// RunSweep's only_cell (--cell) is not an OptionError yet: its message is
// rewritten here until pipeline/src/sweep.cc throws one. Then this goes, and
// {"RunSweep::only_cell", "--cell"} joins OptionFlags().
std::string InFlagTermsUntilSweepThrowsOptionError(std::string message) {
  static const std::pair<std::string, std::string> kNotYetTyped[] = {
      {"RunSweep's only_cell", "--cell"},
      // A sweep's YAML wraps EvaluateOptions::Validate()'s message in its own.
      {"CvOptions::importance_kind impurity", "--importance-kind impurity"},
  };
  for (const auto& [words, flag] : kNotYetTyped) {
    for (auto at = message.find(words); at != std::string::npos; at = message.find(words, at)) {
      message.replace(at, words.size(), flag);
    }
  }
  return message;
}

}  // namespace

const std::vector<OptionFlag>& OptionFlags() {
  static const std::vector<OptionFlag> kFlags = {
      {"GenerateOptions::out_dir", "--out"},
      {"GenerateOptions::jobs", "--jobs"},
      {"GenerateOptions::count", "--count"},
      {"GenerateOptions::png_compression", "--png-compression"},
      {"ImportOptions::out_dir", "--out"},
      {"FeatureTableOptions::jobs", "--jobs"},
      {"EvaluateOptions::group_by", "--group-by"},
      {"CvOptions::importance_kind", "--importance-kind"},
      {"SheetOptions::per_label", "--per-label"},
  };
  return kFlags;
}

std::string ErrorMessageForUser(const std::exception& error) {
  if (const auto* option = dynamic_cast<const base::OptionError*>(&error)) {
    for (const OptionFlag& f : OptionFlags()) {
      if (f.field == option->about().Name()) return option->Naming(f.flag);
    }
  }
  return InFlagTermsUntilSweepThrowsOptionError(error.what());
}

}  // namespace agpush::cli
