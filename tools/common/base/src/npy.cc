#include "agpush/base/npy.h"

#include <cstring>
#include <limits>
#include <stdexcept>

namespace agpush::base {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kPrefix = 10;  // magic (6), version (2), header length (2)
constexpr std::int64_t kMaxElements = std::int64_t{1} << 40;

static_assert(sizeof(float) == 4, "float32");

const char* Descr(NpyType t) { return t == NpyType::kFloat32 ? "<f4" : "<i8"; }
std::size_t ElementBytes(NpyType t) { return t == NpyType::kFloat32 ? 4 : 8; }

// The host must be little-endian for the elements to be copied as they are.
bool LittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

std::string Encode(NpyType type, const std::vector<std::int64_t>& shape, const void* values, std::size_t bytes) {
  if (!LittleEndian()) throw std::runtime_error("EncodeNpy: only little-endian hosts are supported");
  // numpy's own repr of the shape: "(5,)" and "(3, 2)".
  const std::string tuple = shape.size() == 1 ? "(" + std::to_string(shape[0]) + ",)"
                                              : "(" + std::to_string(shape[0]) + ", " + std::to_string(shape[1]) + ")";
  std::string dict = std::string("{'descr': '") + Descr(type) + "', 'fortran_order': False, 'shape': " + tuple + ", }";
  std::size_t total = kPrefix + dict.size() + 1;
  total = (total + 63) / 64 * 64;
  dict.append(total - kPrefix - dict.size() - 1, ' ');
  dict += '\n';
  std::string out(kMagic, 6);
  out += '\x01';
  out += '\x00';
  const auto header_len = static_cast<std::uint16_t>(dict.size());
  out += static_cast<char>(header_len & 0xff);
  out += static_cast<char>(header_len >> 8);
  out += dict;
  out.append(static_cast<const char*>(values), bytes);
  return out;
}

std::invalid_argument Bad(const std::string& source, const std::string& what) {
  return std::invalid_argument(source + ": not an .npy file agpush reads: " + what);
}

// The text after `key` in the header dict, up to the next top-level comma.
std::string Value(const std::string& dict, const std::string& key, const std::string& source) {
  const std::string quoted = "'" + key + "':";
  const auto at = dict.find(quoted);
  if (at == std::string::npos) throw Bad(source, "the header has no '" + key + "'");
  std::size_t i = at + quoted.size();
  while (i < dict.size() && dict[i] == ' ') ++i;
  std::size_t end = i;
  if (end < dict.size() && dict[end] == '(') {
    end = dict.find(')', end);
    if (end == std::string::npos) throw Bad(source, "the shape is not closed");
    return dict.substr(i, end - i + 1);
  }
  while (end < dict.size() && dict[end] != ',' && dict[end] != '}') ++end;
  return dict.substr(i, end - i);
}

std::vector<std::int64_t> ParseShape(const std::string& text, const std::string& source) {
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') throw Bad(source, "shape " + text + " is not a tuple");
  std::vector<std::int64_t> shape;
  std::size_t i = 1;
  while (i < text.size() - 1) {
    while (i < text.size() - 1 && (text[i] == ' ' || text[i] == ',')) ++i;
    if (i >= text.size() - 1) break;
    std::int64_t v = 0;
    std::size_t digits = 0;
    while (i < text.size() - 1 && text[i] >= '0' && text[i] <= '9') {
      if (v > kMaxElements) throw Bad(source, "shape " + text + " is too large");
      v = v * 10 + (text[i] - '0');
      ++i;
      ++digits;
    }
    if (digits == 0) throw Bad(source, "shape " + text + " is not a tuple of sizes");
    shape.push_back(v);
  }
  if (shape.empty() || shape.size() > 2) throw Bad(source, "shape " + text + " must have one or two dimensions");
  return shape;
}

}  // namespace

std::string EncodeNpyFloat32(const float* values, std::int64_t rows, std::int64_t cols) {
  return Encode(NpyType::kFloat32, {rows, cols}, values, static_cast<std::size_t>(rows * cols) * 4);
}

std::string EncodeNpyInt64(const std::int64_t* values, std::int64_t n) {
  return Encode(NpyType::kInt64, {n}, values, static_cast<std::size_t>(n) * 8);
}

NpyArray DecodeNpy(const std::string& bytes, const std::string& source) {
  if (!LittleEndian()) throw std::runtime_error("DecodeNpy: only little-endian hosts are supported");
  if (bytes.size() < kPrefix || bytes.compare(0, 6, kMagic, 6) != 0) throw Bad(source, "no \\x93NUMPY magic");
  if (bytes[6] != '\x01' || bytes[7] != '\x00') {
    throw Bad(source, "format version " + std::to_string(static_cast<unsigned char>(bytes[6])) + "." +
                          std::to_string(static_cast<unsigned char>(bytes[7])) + " (agpush reads 1.0)");
  }
  const std::size_t header_len =
      static_cast<unsigned char>(bytes[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  if (bytes.size() < kPrefix + header_len) throw Bad(source, "truncated inside its header");
  const std::string dict = bytes.substr(kPrefix, header_len);
  if (dict.empty() || dict.front() != '{' || dict.find('}') == std::string::npos) throw Bad(source, "the header is not a dict");
  NpyArray a;
  const std::string descr = Value(dict, "descr", source);
  if (descr == "'<f4'") a.type = NpyType::kFloat32;
  else if (descr == "'<i8'") a.type = NpyType::kInt64;
  else throw Bad(source, "element type " + descr + " (agpush reads '<f4' and '<i8')");
  if (Value(dict, "fortran_order", source) != "False") throw Bad(source, "Fortran order");
  a.shape = ParseShape(Value(dict, "shape", source), source);
  std::int64_t elements = 1;
  for (std::int64_t d : a.shape) {
    if (d != 0 && elements > kMaxElements / d) throw Bad(source, "the shape is too large");
    elements *= d;
  }
  const std::size_t data = bytes.size() - kPrefix - header_len;
  if (data != static_cast<std::size_t>(elements) * ElementBytes(a.type)) {
    throw Bad(source, "its shape needs " + std::to_string(elements * static_cast<std::int64_t>(ElementBytes(a.type))) +
                          " bytes of data, it has " + std::to_string(data));
  }
  a.data = bytes.substr(kPrefix + header_len);
  return a;
}

std::vector<float> NpyFloat32Values(const NpyArray& a, const std::string& source) {
  if (a.type != NpyType::kFloat32) throw std::invalid_argument(source + ": holds int64, expected float32");
  std::vector<float> v(a.data.size() / 4);
  if (!v.empty()) std::memcpy(v.data(), a.data.data(), a.data.size());
  return v;
}

std::vector<std::int64_t> NpyInt64Values(const NpyArray& a, const std::string& source) {
  if (a.type != NpyType::kInt64) throw std::invalid_argument(source + ": holds float32, expected int64");
  std::vector<std::int64_t> v(a.data.size() / 8);
  if (!v.empty()) std::memcpy(v.data(), a.data.data(), a.data.size());
  return v;
}

}  // namespace agpush::base
