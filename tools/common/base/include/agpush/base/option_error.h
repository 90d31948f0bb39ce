#pragma once
/// @file
/// A bad value of one field of an options struct, as a type: the field is
/// data, not words in the message, so that a front end which sets the field
/// under another name (the CLI's --jobs for GenerateOptions::jobs) can say
/// the same with its own name and no rewriting of text.
///
///   throw base::OptionError({"GenerateOptions", "jobs"}, "must be >= 0, got -1", "generate");
///   // what():        "generate: GenerateOptions::jobs must be >= 0, got -1"
///   // Naming("--jobs"): "generate: --jobs must be >= 0, got -1"

#include <stdexcept>
#include <string>

namespace agpush::base {

/// Which field of which options struct, as spelled in the code.
struct OptionField {
  std::string options;  ///< the struct, "GenerateOptions"
  std::string field;    ///< its member, "out_dir"

  /// "GenerateOptions::out_dir".
  std::string Name() const { return options + "::" + field; }
};

class OptionError : public std::invalid_argument {
 public:
  /// what() is "<context>: <options>::<field> <problem>", or without
  /// "<context>: " when `context` is empty.
  OptionError(OptionField about, std::string problem, std::string context = "");

  /// A required field left empty. The struct's field "is empty"; the flag
  /// that fills it "is required", since the user did not give it.
  static OptionError Missing(OptionField about, std::string context = "");

  const OptionField& about() const { return about_; }

  /// The message with the field called `name` (a flag) instead of by the
  /// struct's spelling, the rest word for word.
  std::string Naming(const std::string& name) const;

 private:
  OptionError(OptionField about, std::string problem, std::string problem_when_named, std::string context);

  OptionField about_;
  std::string problem_when_named_;
  std::string context_;
};

}  // namespace agpush::base
