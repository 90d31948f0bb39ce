#pragma once
/// @file
/// The small CSV vocabulary shared by every agpush file format: fields are
/// split on commas with RFC 4180 double quotes. Numbers are written with
/// FormatG9 (numbers.h).

#include <string>
#include <vector>

namespace agpush::base {

/// Splits one CSV line; a field may be double-quoted, with "" for a quote.
std::vector<std::string> SplitCsvLine(const std::string& line);

/// Quotes a field when it holds a comma, quote or newline (or always, if asked).
std::string QuoteCsvField(const std::string& field, bool always = false);

}  // namespace agpush::base
