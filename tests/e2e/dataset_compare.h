#pragma once
/// @file
/// Byte-for-byte comparison of two dataset folders, for the determinism tests.

#include <string>
#include <vector>

namespace agpush::test {

/// Relative paths of every regular file under `dir` (sorted), except those
/// named in `ignore` (e.g. "dataset.yaml").
std::vector<std::string> ListFiles(const std::string& dir, const std::vector<std::string>& ignore = {});

/// The first difference between two trees ("" when identical): a file only
/// in one of them, or a file whose bytes differ.
std::string FirstDifference(const std::string& a, const std::string& b, const std::vector<std::string>& ignore);

}  // namespace agpush::test
