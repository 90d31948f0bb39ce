#pragma once
/// @file
/// Every enum's words are written once, in a table beside the enum, and
/// ToString / FromString / the "known: ..." list of error messages all read
/// that table. The CLI, the YAML files and the CSV columns use the same words.
///
///   inline constexpr base::EnumTable<Label, 5> kLabelNames = {{{Label::kTopple, "topple"}, ...}};
///   std::string ToString(Label l) { return base::EnumToString(kLabelNames, l); }

#include "agpush/base/names.h"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace agpush::base {

template <typename E, std::size_t N>
using EnumTable = std::array<std::pair<E, const char*>, N>;

/// The word of `value`; throws std::invalid_argument for a value outside the
/// enum (a bad cast), so that an options struct's Validate() can call it.
template <typename E, std::size_t N>
std::string EnumToString(const EnumTable<E, N>& table, E value) {
  for (const auto& [e, word] : table) {
    if (e == value) return word;
  }
  throw std::invalid_argument("enum value " + std::to_string(static_cast<long long>(value)) + " has no name");
}

/// The words of the table, in its order.
template <typename E, std::size_t N>
std::vector<std::string> EnumWords(const EnumTable<E, N>& table) {
  std::vector<std::string> words;
  for (const auto& entry : table) words.emplace_back(entry.second);
  return words;
}

/// The enumerator of `word`; throws std::invalid_argument
/// "unknown <what> '<word>' (known: a, b, c)".
template <typename E, std::size_t N>
E EnumFromString(const EnumTable<E, N>& table, const std::string& word, const std::string& what) {
  for (const auto& [e, w] : table) {
    if (word == w) return e;
  }
  throw std::invalid_argument("unknown " + what + " '" + word + "' (known: " + JoinNames(EnumWords(table)) + ")");
}

}  // namespace agpush::base
