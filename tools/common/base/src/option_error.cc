#include "agpush/base/option_error.h"

#include <utility>

namespace agpush::base {
namespace {

std::string Message(const std::string& context, const std::string& name, const std::string& problem) {
  return (context.empty() ? "" : context + ": ") + name + " " + problem;
}

}  // namespace

OptionError::OptionError(OptionField about, std::string problem, std::string context)
    : OptionError(std::move(about), problem, problem, std::move(context)) {}

OptionError::OptionError(OptionField about, std::string problem, std::string problem_when_named, std::string context)
    : std::invalid_argument(Message(context, about.Name(), problem)),
      about_(std::move(about)),
      problem_when_named_(std::move(problem_when_named)),
      context_(std::move(context)) {}

OptionError OptionError::Missing(OptionField about, std::string context) {
  return OptionError(std::move(about), "is empty", "is required", std::move(context));
}

std::string OptionError::Naming(const std::string& name) const {
  return Message(context_, name, problem_when_named_);
}

}  // namespace agpush::base
