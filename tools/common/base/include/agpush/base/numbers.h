#pragma once
/// @file
/// Numbers as text, locale-free: the two ways agpush writes them and the
/// strict parsers that read them back.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace agpush::base {

/// %.9g, with "nan"/"inf"/"-inf" for non-finite values: round-trips a float
/// exactly; every CSV number agpush writes.
std::string FormatG9(double value);

/// The shortest %g text (at least 15 significant digits' worth of %g layout,
/// at most 17) that reads back as the same double: resolved scenarios and
/// sweep values say 0.03, not 0.029999999999999999, and 30, not 3e+01.
std::string FormatShortest(double value);

/// Four decimals (%.4f) for tables people read, "-" for NaN (a metric that
/// does not exist, e.g. an excluded class's F1).
std::string FormatFixed4(double value);

/// Parses a finite double; throws std::invalid_argument "<what>: '<text>' is not a finite number".
double ParseDouble(const std::string& text, const std::string& what);

/// A decimal whole number of type T (an optional '-' and digits: no '+',
/// spaces, fraction, exponent or hex). Throws std::invalid_argument
/// "<what>: '<text>' is not an integer", or "<what>: '<text>' is out of range
/// [<min>, <max>]" for a whole number T cannot hold (-1 for an unsigned type).
template <typename T>
T ParseInteger(const std::string& text, const std::string& what);

extern template int ParseInteger<int>(const std::string&, const std::string&);
extern template long ParseInteger<long>(const std::string&, const std::string&);
extern template long long ParseInteger<long long>(const std::string&, const std::string&);
extern template unsigned ParseInteger<unsigned>(const std::string&, const std::string&);
extern template unsigned long ParseInteger<unsigned long>(const std::string&, const std::string&);
extern template unsigned long long ParseInteger<unsigned long long>(const std::string&, const std::string&);

inline std::int64_t ParseInt64(const std::string& text, const std::string& what) {
  return ParseInteger<std::int64_t>(text, what);
}
inline std::uint64_t ParseUint64(const std::string& text, const std::string& what) {
  return ParseInteger<std::uint64_t>(text, what);
}

/// An optional '-' and at least one decimal digit, nothing else.
bool IsDecimalInteger(const std::string& text);

/// "<what>: '<text>' is out of range [<min>, <max>]" for a whole number
/// outside a documented bound (or the type's), the wording ParseInteger uses.
std::string OutOfRangeMessage(const std::string& what, const std::string& text, long double min, long double max);

/// ParseInteger within [min, max]: a whole number outside them, or outside
/// T's range, is "<what>: '<text>' is out of range [<min>, <max>]".
template <typename T>
T ParseIntegerIn(const std::string& text, const std::string& what, T min, T max) {
  T value{};
  try {
    value = ParseInteger<T>(text, what);
  } catch (const std::invalid_argument&) {
    if (!IsDecimalInteger(text)) throw;
    throw std::invalid_argument(OutOfRangeMessage(what, text, min, max));
  }
  if (value < min || value > max) throw std::invalid_argument(OutOfRangeMessage(what, text, min, max));
  return value;
}


}  // namespace agpush::base
