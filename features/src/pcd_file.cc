#include "agpush/features/pcd_file.h"

#include "agpush/base/files.h"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace agpush::features {
namespace {

constexpr std::int64_t kMaxPoints = 100'000'000;
// LZF's densest back-reference copies 264 bytes for 3 bytes of input, so no
// block decompresses to more than 88 times its size; PCL's header check lets
// a few bytes claim gigabytes.
constexpr std::int64_t kLzfMaxExpansion = 88;

std::vector<std::string> Tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::int64_t Integer(const std::string& text, const std::string& where) {
  if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument(where + ": '" + text + "' is not a non-negative integer");
  }
  return std::stoll(text);
}

void CheckNumber(const std::string& text, const std::string& where) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw std::invalid_argument(where + ": '" + text + "' is not a number");
}

struct Header {
  std::vector<std::string> fields, sizes, types, counts;
  std::int64_t width = -1, height = -1, points = -1;
  std::string data;
};

// Reads header lines until DATA; returns the offset just past the DATA line.
std::size_t ReadHeaderLines(const std::string& bytes, const std::string& path, Header* h) {
  std::size_t pos = 0;
  for (int line_no = 1;; ++line_no) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) throw std::invalid_argument(path + ": the PCD header has no DATA line");
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ":" + std::to_string(line_no);
    const auto t = Tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    const std::vector<std::string> rest(t.begin() + 1, t.end());
    const std::string& key = t[0];
    if (key == "VERSION") continue;
    if (key == "FIELDS") h->fields = rest;
    else if (key == "SIZE") h->sizes = rest;
    else if (key == "TYPE") h->types = rest;
    else if (key == "COUNT") h->counts = rest;
    else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (rest.size() != 1) throw std::invalid_argument(where + ": " + key + " takes one integer");
      (key == "WIDTH" ? h->width : key == "HEIGHT" ? h->height : h->points) = Integer(rest[0], where + ": " + key);
    } else if (key == "VIEWPOINT") {
      if (rest.size() != 7) throw std::invalid_argument(where + ": VIEWPOINT takes 7 numbers (x y z qw qx qy qz)");
      std::string text;
      bool finite = true;
      for (const auto& v : rest) {
        CheckNumber(v, where + ": VIEWPOINT");
        finite = finite && std::isfinite(std::strtod(v.c_str(), nullptr));
        text += (text.empty() ? "" : " ") + v;
      }
      // PCL's reader leaves the pose uninitialised on "nan", so it is refused here.
      if (!finite) {
        throw std::invalid_argument(where + ": VIEWPOINT " + text + " is not finite (NaN or Inf); it is the camera "
                                    "pose x y z qw qx qy qz, which orients the normals");
      }
    } else if (key == "DATA") {
      if (rest.size() != 1 || (rest[0] != "ascii" && rest[0] != "binary" && rest[0] != "binary_compressed")) {
        throw std::invalid_argument(where + ": DATA must be ascii, binary or binary_compressed");
      }
      h->data = rest[0];
      return pos;
    } else {
      throw std::invalid_argument(where + ": unknown PCD header key '" + key + "'");
    }
  }
}

std::int64_t PointBytes(const Header& h, const std::string& path) {
  const std::size_t n = h.fields.size();
  if (n == 0) throw std::invalid_argument(path + ": the PCD header has no FIELDS");
  std::vector<std::string> counts = h.counts.empty() ? std::vector<std::string>(n, "1") : h.counts;
  if (h.sizes.size() != n || h.types.size() != n || counts.size() != n) {
    throw std::invalid_argument(path + ": the PCD header lists " + std::to_string(n) + " FIELDS but " +
                                std::to_string(h.sizes.size()) + " SIZE, " + std::to_string(h.types.size()) + " TYPE and " +
                                std::to_string(counts.size()) + " COUNT entries");
  }
  std::int64_t bytes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& s = h.sizes[i];
    const std::string& t = h.types[i];
    if (s != "1" && s != "2" && s != "4" && s != "8") throw std::invalid_argument(path + ": PCD field size '" + s + "' is not 1, 2, 4 or 8");
    if (t != "I" && t != "U" && t != "F") throw std::invalid_argument(path + ": PCD field type '" + t + "' is not I, U or F");
    if (t == "F" && s != "4" && s != "8") throw std::invalid_argument(path + ": PCD float field of size " + s);
    const std::int64_t count = Integer(counts[i], path + ": COUNT");
    if (count < 1 || count > 100000) throw std::invalid_argument(path + ": PCD field count " + counts[i] + " is out of range");
    bytes += std::stoll(s) * count;
  }
  for (const char* axis : {"x", "y", "z"}) {
    bool found = false;
    for (std::size_t i = 0; i < n; ++i) found |= h.fields[i] == axis && h.types[i] == "F" && counts[i] == "1";
    if (!found) throw std::invalid_argument(path + ": the PCD has no float field " + axis);
  }
  return bytes;
}

}  // namespace

PcdLayout CheckPcdHeader(const std::string& bytes, const std::string& path) {
  Header h;
  PcdLayout layout;
  layout.header_bytes = ReadHeaderLines(bytes, path, &h);
  layout.data = h.data;
  layout.point_bytes = PointBytes(h, path);
  if (h.width < 0 || h.height < 0) throw std::invalid_argument(path + ": the PCD header needs WIDTH and HEIGHT");
  if (h.height > 0 && h.width > kMaxPoints / h.height) {
    throw std::invalid_argument(path + ": WIDTH × HEIGHT is more than 10^8 points");
  }
  layout.points = h.width * h.height;
  if (h.points >= 0 && h.points != layout.points) {
    throw std::invalid_argument(path + ": POINTS " + std::to_string(h.points) + " is not WIDTH × HEIGHT = " +
                                std::to_string(layout.points));
  }
  const std::int64_t data_left = static_cast<std::int64_t>(bytes.size() - layout.header_bytes);
  const std::int64_t raw = layout.points * layout.point_bytes;
  if (h.data == "binary" && data_left < raw) {
    throw std::invalid_argument(path + ": truncated: " + std::to_string(layout.points) + " points need " +
                                std::to_string(raw) + " bytes of binary data, the file has " + std::to_string(data_left));
  }
  if (h.data == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};
    if (data_left < 8) throw std::invalid_argument(path + ": truncated: no compressed block sizes");
    std::memcpy(sizes, bytes.data() + layout.header_bytes, sizeof(sizes));
    const std::int64_t compressed = sizes[0], uncompressed = sizes[1];
    if (compressed > data_left - 8) {
      throw std::invalid_argument(path + ": truncated: the compressed block has " + std::to_string(compressed) +
                                  " bytes, the file " + std::to_string(data_left - 8));
    }
    if (uncompressed != raw || (raw > 0 && uncompressed > kLzfMaxExpansion * compressed)) {
      throw std::invalid_argument(path + ": corrupt: the compressed block decompresses to " + std::to_string(uncompressed) +
                                  " bytes, " + std::to_string(layout.points) + " points need " + std::to_string(raw));
    }
  }
  return layout;
}

void ParsePcd(const std::string& bytes, const std::string& source, pcl::PCLPointCloud2* blob, Eigen::Vector4f* origin,
              Eigen::Quaternionf* orientation) {
  CheckPcdHeader(bytes, source);
  // PCL's in-memory entry points (what PCDReader::read does after mapping a
  // file), so that a tar member is read without a temporary file.
  std::istringstream in(bytes, std::ios::binary);
  pcl::PCDReader reader;
  int version = 0, data_type = 0;
  unsigned int data_index = 0;
  if (reader.readHeader(in, *blob, *origin, *orientation, version, data_type, data_index) < 0) {
    throw std::runtime_error(source + ": not a readable PCD file");
  }
  // As PCDReader::read does for a file: the ascii body from data_index on.
  in.clear();
  in.seekg(data_index);
  const int body = data_type == 0 ? reader.readBodyASCII(in, *blob, version)
                                  : reader.readBodyBinary(reinterpret_cast<const unsigned char*>(bytes.data()), *blob,
                                                          version, data_type == 2, data_index);
  if (body < 0) throw std::runtime_error(source + ": not a readable PCD file");
  // pcl::fromPCLPointCloud2 takes &points[0] of an empty cloud (UBSan).
  if (blob->width * blob->height == 0 || blob->data.empty()) throw std::invalid_argument(source + ": the cloud is empty");
}

void ReadPcdFile(const std::string& path, pcl::PCLPointCloud2* blob, Eigen::Vector4f* origin,
                 Eigen::Quaternionf* orientation) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such PCD file");
  ParsePcd(base::ReadTextFile(path, "PCD"), path, blob, origin, orientation);
}

}  // namespace agpush::features
