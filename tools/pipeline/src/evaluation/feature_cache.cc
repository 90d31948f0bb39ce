#include "agpush/pipeline/evaluation/feature_cache.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace agpush::pipeline {
namespace {

constexpr char kMagic[] = "AGPUSH-FEATURES 1";

// Reads the line starting at *pos; false at the end of the bytes.
bool NextLine(const std::string& bytes, std::size_t* pos, std::string* line) {
  const std::size_t end = bytes.find('\n', *pos);
  if (end == std::string::npos) return false;
  *line = bytes.substr(*pos, end - *pos);
  *pos = end + 1;
  return true;
}

// A decimal integer filling `text` exactly (no sign games, no overflow).
bool ParseCount(const std::string& text, long long* value) {
  if (text.empty() || text.size() > 18) return false;
  if (!std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  *value = std::stoll(text);
  return true;
}

bool ParseKeyValue(const std::string& line, const std::string& key, long long* value) {
  return line.rfind(key + " ", 0) == 0 && ParseCount(line.substr(key.size() + 1), value);
}

}  // namespace

std::string FormatFeatureCache(const std::string& descriptor, const std::vector<std::int64_t>& ids,
                               const CachedDescriptor& c) {
  std::ostringstream out;
  out << kMagic << "\ndescriptor " << descriptor << "\nrows " << c.X.rows() << " cols " << c.X.cols() << "\nfailed "
      << c.failed.size() << "\n";
  for (const auto& [index, reason] : c.failed) {
    std::string one_line = reason;
    std::replace(one_line.begin(), one_line.end(), '\n', ' ');
    out << index << " " << one_line << "\n";
  }
  std::string body = out.str();
  body.append(reinterpret_cast<const char*>(ids.data()), sizeof(std::int64_t) * ids.size());
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = c.X;
  body.append(reinterpret_cast<const char*>(rm.data()), sizeof(float) * static_cast<std::size_t>(rm.size()));
  return body;
}

std::optional<CachedDescriptor> ParseFeatureCache(const std::string& bytes, const std::string& descriptor,
                                                  const std::vector<std::int64_t>& ids, int cols) {
  std::size_t pos = 0;
  std::string line;
  if (!NextLine(bytes, &pos, &line) || line != kMagic) return std::nullopt;
  if (!NextLine(bytes, &pos, &line) || line != "descriptor " + descriptor) return std::nullopt;
  if (!NextLine(bytes, &pos, &line) || line != "rows " + std::to_string(ids.size()) + " cols " + std::to_string(cols)) {
    return std::nullopt;
  }
  long long failed = 0;
  if (!NextLine(bytes, &pos, &line) || !ParseKeyValue(line, "failed", &failed)) return std::nullopt;
  if (failed > static_cast<long long>(ids.size())) return std::nullopt;
  CachedDescriptor c;
  for (long long i = 0; i < failed; ++i) {
    if (!NextLine(bytes, &pos, &line)) return std::nullopt;
    const std::size_t space = line.find(' ');
    long long index = 0;
    if (space == std::string::npos || !ParseCount(line.substr(0, space), &index)) return std::nullopt;
    c.failed[index] = line.substr(space + 1);
  }
  const std::size_t rows = ids.size();
  const std::size_t values = rows * static_cast<std::size_t>(cols);
  if (bytes.size() - pos != sizeof(std::int64_t) * rows + sizeof(float) * values) return std::nullopt;
  if (rows > 0 && std::memcmp(bytes.data() + pos, ids.data(), sizeof(std::int64_t) * rows) != 0) return std::nullopt;
  pos += sizeof(std::int64_t) * rows;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm(static_cast<Eigen::Index>(rows), cols);
  if (values > 0) std::memcpy(rm.data(), bytes.data() + pos, sizeof(float) * values);
  c.X = rm;
  return c;
}

}  // namespace agpush::pipeline
