#pragma once
// Private to agpush::sim: the wording of option checks, shared so that every
// Validate() names the struct, the field, the rule and the value alike.

#include <sstream>
#include <stdexcept>
#include <string>

namespace agpush::sim::detail {

inline std::string FormatNumber(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

/// Throws std::invalid_argument("<what>: <field> must be <rule>, got <value>") unless ok.
inline void Require(bool ok, const std::string& what, const std::string& field, const std::string& rule, double value) {
  if (!ok) throw std::invalid_argument(what + ": " + field + " must be " + rule + ", got " + FormatNumber(value));
}

}  // namespace agpush::sim::detail
