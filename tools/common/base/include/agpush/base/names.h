#pragma once
/// @file
/// Names that agpush writes into paths and keys (scenario, object and sample
/// names), and the "known: a, b, c" lists of its error messages.

#include <string>
#include <vector>

namespace agpush::base {

/// True when `name` is non-empty and matches [A-Za-z0-9_-]+: safe in file
/// names, CSV fields and YAML scalars without quoting.
bool IsPlainName(const std::string& name);

/// "a, b, c".
std::string JoinNames(const std::vector<std::string>& items);

/// "a, b or c": the choices of a "must be ..." message.
std::string JoinAlternatives(const std::vector<std::string>& items);

}  // namespace agpush::base
