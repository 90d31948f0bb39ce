#pragma once
/// @file
/// The small CSV vocabulary shared by every agpush file format: numbers are
/// written with %.9g (round-trips a float exactly, and is locale-free), fields
/// are split on commas with RFC 4180 double quotes.

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::features {

/// %.9g, with "nan"/"inf"/"-inf" for non-finite values.
std::string FormatG9(double value);

/// Splits one CSV line; a field may be double-quoted, with "" for a quote.
std::vector<std::string> SplitCsvLine(const std::string& line);

/// Quotes a field when it holds a comma, quote or newline (or always, if asked).
std::string QuoteCsvField(const std::string& field, bool always = false);

/// Parses a finite double; throws std::invalid_argument "<what>: '<text>' is not a number".
double ParseCsvDouble(const std::string& text, const std::string& what);

/// Whole numbers; throw std::invalid_argument "<what>: '<text>' is not an integer".
std::int64_t ParseInt64(const std::string& text, const std::string& what);
std::uint64_t ParseUint64(const std::string& text, const std::string& what);

/// Reads a whole file; throws std::runtime_error "<path>: cannot read <kind> file".
std::string ReadTextFile(const std::string& path, const std::string& kind);

}  // namespace agpush::features
