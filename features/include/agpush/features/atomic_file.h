#pragma once
/// @file
/// Crash-safe file writes: every agpush output is written to a temporary file
/// beside its destination and renamed over it, so that a reader (or a rerun
/// after kill -9) sees either the old file or the complete new one, never a
/// truncated one.

#include <string>

namespace agpush::features {

/// Writes `content` to `path` through "<path>.tmp.<pid>" and rename(2).
/// Throws std::runtime_error naming the path and the system error (e.g. "No
/// space left on device"); the temporary file is removed and an existing
/// `path` is left untouched.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace agpush::features
