#include "agpush/option_flags.h"

#include "agpush/base/option_error.h"


namespace agpush::cli {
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
      {"RunSweep::only_cell", "--cell"},
  };
  return kFlags;
}

std::string ErrorMessageForUser(const std::exception& error) {
  if (const auto* option = dynamic_cast<const base::OptionError*>(&error)) {
    for (const OptionFlag& f : OptionFlags()) {
      if (f.field == option->about().Name()) return option->Naming(f.flag);
    }
  }
  return error.what();
}

}  // namespace agpush::cli
