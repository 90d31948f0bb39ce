#include "agpush/command.h"

#include <iostream>
#include <stdexcept>

namespace agpush::cli {
namespace {

// "--flag=value" → "--flag".
std::string FlagOf(const std::string& arg) { return arg.substr(0, arg.find('=')); }

}  // namespace

Command::Command(std::string name, const std::string& description)
    : name_(std::move(name)), app_(description, "agpush " + name_) {
  app_.set_help_flag("-h,--help", "print this help and exit");
  app_.allow_extras(false);
  // Every flag's help shows the value it has when not given.
  app_.option_defaults()->always_capture_default();
  // As before CLI11: a flag given twice keeps its last value, so wrappers may
  // prepend defaults that the user's own flags override.
  app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

bool Command::Parse(const std::vector<std::string>& args) {
  // CLI11 consumes the vector from its back.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app_.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    // A help text that states its default itself ("(default: the scenario's)")
    // says more than the placeholder value behind it.
    for (CLI::Option* option : app_.get_options()) {
      if (option->get_description().find("default") != std::string::npos) option->default_str("");
    }
    std::cout << app_.help();
    return false;
  } catch (const CLI::ExtrasError&) {
    const std::vector<std::string> extras = app_.remaining();
    const std::string first = extras.empty() ? "" : extras.front();
    if (first.rfind("-", 0) == 0) throw std::invalid_argument(name_ + ": unknown option " + FlagOf(first));
    throw std::invalid_argument(name_ + ": unexpected argument '" + first + "'");
  } catch (const CLI::ArgumentMismatch& e) {
    const std::string what = e.what();
    throw std::invalid_argument(name_ + ": " + what.substr(0, what.find(':')) + " needs a value");
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(name_ + ": " + e.what());
  }
  return true;
}

void Command::Require(const CLI::Option* option) {
  if (option->count() == 0) throw std::invalid_argument("missing required " + option->get_name());
}

pipeline::StorageLayout LayoutFromFlag(const std::string& command, const std::string& text) {
  try {
    return pipeline::StorageLayoutFromString(text, "layout");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(command + ": --layout: " + e.what());
  }
}

}  // namespace agpush::cli
