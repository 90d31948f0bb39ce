#include "forest_file.h"

#include "agpush/base/files.h"
#include "agpush/learning/seeding.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace agpush::learning::internal {
namespace {

// Codes in the file; never renumber them.
std::uint32_t BackendCode(ForestBackend backend) {
  switch (backend) {
    case ForestBackend::kAgpush:
      return 0;
    case ForestBackend::kOpenCvRTrees:
      return 1;
  }
  throw std::invalid_argument("unknown forest backend " + std::to_string(static_cast<int>(backend)));
}

std::uint32_t TaskCode(ForestTask task) { return task == ForestTask::kClassification ? 0 : 1; }

// FNV-1a 64 of the bytes (learning::FitKey is that hash).
std::uint64_t Checksum(const std::string& bytes) { return FitKey(bytes); }

std::string Hex(std::uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof(buf), "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

void ByteWriter::PutU32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void ByteWriter::PutU64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void ByteWriter::PutF32(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  PutU32(bits);
}

void ByteWriter::PutF64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  PutU64(bits);
}

void ByteReader::Need(std::size_t count) const {
  if (remaining() < count) {
    throw std::runtime_error(what_ + ": truncated: needs " + std::to_string(count) + " more bytes at offset " +
                             std::to_string(position_) + ", " + std::to_string(remaining()) + " left");
  }
}

std::uint8_t ByteReader::GetU8() {
  Need(1);
  return static_cast<std::uint8_t>(bytes_[position_++]);
}

std::uint32_t ByteReader::GetU32() {
  Need(4);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes_[position_++])) << (8 * i);
  return v;
}

std::uint64_t ByteReader::GetU64() {
  Need(8);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[position_++])) << (8 * i);
  return v;
}

float ByteReader::GetF32() {
  const std::uint32_t bits = GetU32();
  float v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

double ByteReader::GetF64() {
  const std::uint64_t bits = GetU64();
  double v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

std::uint32_t ByteReader::GetCount(std::size_t item_bytes, const std::string& of) {
  const std::uint32_t count = GetU32();
  if (static_cast<std::uint64_t>(count) * item_bytes > remaining()) {
    throw std::runtime_error(what_ + ": truncated: " + of + " announces " + std::to_string(count) + " items of " +
                             std::to_string(item_bytes) + " bytes, " + std::to_string(remaining()) + " bytes left");
  }
  return count;
}

std::string ByteReader::GetBytes(std::size_t count) {
  Need(count);
  std::string out = bytes_.substr(position_, count);
  position_ += count;
  return out;
}

void ByteReader::ExpectEnd() const {
  if (remaining() != 0) {
    throw std::runtime_error(what_ + ": corrupt: " + std::to_string(remaining()) + " unexpected bytes at the end");
  }
}

void WriteForestFile(const std::string& path, const ForestFileHeader& header, const std::string& payload) {
  base::WriteFileAtomically(path, EncodeForestFile(header, payload));
}

std::string EncodeForestFile(const ForestFileHeader& header, const std::string& payload) {
  const ForestOptions& o = header.options;
  ByteWriter out;
  out.PutBytes(std::string(kForestFileMagic, sizeof(kForestFileMagic)));
  out.PutU32(kForestFileVersion);
  out.PutU32(BackendCode(o.backend));
  out.PutU32(TaskCode(header.task));
  out.PutU32(static_cast<std::uint32_t>(header.n_features));
  out.PutU32(static_cast<std::uint32_t>(header.n_classes));
  out.PutU32(static_cast<std::uint32_t>(o.trees));
  out.PutU32(static_cast<std::uint32_t>(o.max_depth));
  out.PutU32(static_cast<std::uint32_t>(o.min_samples_per_node));
  out.PutU32(static_cast<std::uint32_t>(o.mtry));
  out.PutU32(o.compute_importance ? 1 : 0);
  out.PutU64(payload.size());
  out.PutBytes(payload);
  ByteWriter checksum;
  checksum.PutU64(Checksum(out.bytes()));
  out.PutBytes(checksum.bytes());
  return out.bytes();
}

ForestFileHeader ReadForestFile(const std::string& path, std::string* payload) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  return DecodeForestFile(std::move(bytes), path, payload);
}

namespace {

void CheckMagic(const std::string& bytes, const std::string& path) {
  const std::string magic(kForestFileMagic, sizeof(kForestFileMagic));
  if (bytes.size() < magic.size()) {
    if (magic.compare(0, bytes.size(), bytes) == 0) {
      throw std::runtime_error(path + ": truncated: " + std::to_string(bytes.size()) + " bytes, not even the magic");
    }
    throw std::runtime_error(path + ": not an agpush forest file (no 'AGPUSHRF' magic)");
  }
  if (bytes.compare(0, magic.size(), magic) != 0) {
    throw std::runtime_error(path + ": not an agpush forest file (no 'AGPUSHRF' magic)");
  }
}

// The version is checked before the file's size, so that a newer file with
// a longer header is reported as newer, not as truncated.
void CheckVersion(std::uint32_t version, std::size_t file_bytes, const std::string& path) {
  if (version > kForestFileVersion) {
    throw std::runtime_error(path + ": format version " + std::to_string(version) +
                             " is newer than this build reads (" + std::to_string(kForestFileVersion) + ")");
  }
  if (version == 0) throw std::runtime_error(path + ": corrupt: format version 0");
  if (file_bytes < kForestFileHeaderBytes + 8) {
    throw std::runtime_error(path + ": truncated: " + std::to_string(file_bytes) +
                             " bytes, the header and checksum alone take " +
                             std::to_string(kForestFileHeaderBytes + 8));
  }
}

// The header as stored: the codes not yet checked or decoded.
struct StoredHeader {
  ForestFileHeader header;  // the counts and options read so far
  std::uint32_t backend_code = 0;
  std::uint32_t task_code = 0;
  std::uint32_t importance = 0;
  std::uint64_t payload_size = 0;
};

StoredHeader ReadStoredHeader(const std::string& bytes, const std::string& path) {
  ByteReader in(bytes, path);
  in.GetBytes(sizeof(kForestFileMagic));
  CheckVersion(in.GetU32(), bytes.size(), path);
  StoredHeader stored;
  stored.backend_code = in.GetU32();
  stored.task_code = in.GetU32();
  ForestFileHeader& header = stored.header;
  header.n_features = static_cast<int>(in.GetU32());
  header.n_classes = static_cast<int>(in.GetU32());
  ForestOptions& o = header.options;
  o.trees = static_cast<int>(in.GetU32());
  o.max_depth = static_cast<int>(in.GetU32());
  o.min_samples_per_node = static_cast<int>(in.GetU32());
  o.mtry = static_cast<int>(in.GetU32());
  stored.importance = in.GetU32();
  stored.payload_size = in.GetU64();
  return stored;
}

// Checks the file's size against the header and its checksum, and drops the
// checksum from *bytes.
void CheckAndStripChecksum(std::uint64_t payload_size, const std::string& path, std::string* bytes) {
  const std::uint64_t expected = kForestFileHeaderBytes + payload_size + 8;
  if (payload_size > bytes->size() || expected > bytes->size()) {
    throw std::runtime_error(path + ": truncated: " + std::to_string(bytes->size()) + " bytes, the header announces " +
                             std::to_string(expected));
  }
  if (expected < bytes->size()) {
    throw std::runtime_error(path + ": corrupt: " + std::to_string(bytes->size() - expected) +
                             " bytes after the checksum");
  }
  ByteReader tail(*bytes, path);
  tail.GetBytes(bytes->size() - 8);
  const std::uint64_t stored = tail.GetU64();
  bytes->resize(bytes->size() - 8);
  const std::uint64_t computed = Checksum(*bytes);
  if (stored != computed) {
    throw std::runtime_error(path + ": corrupt: checksum mismatch (stored " + Hex(stored) + ", computed " +
                             Hex(computed) + ")");
  }
}

ForestBackend BackendFromCode(std::uint32_t code, const std::string& path) {
  switch (code) {
    case 0:
      return ForestBackend::kAgpush;
    case 1:
      return ForestBackend::kOpenCvRTrees;
    default:
      throw std::runtime_error(path + ": unknown backend code " + std::to_string(code) +
                               " (known: 0 = agpush, 1 = opencv-rtrees)");
  }
}

// The header with its codes decoded, checked as a whole.
ForestFileHeader DecodeStoredHeader(const StoredHeader& stored, const std::string& path) {
  ForestFileHeader header = stored.header;
  ForestOptions& o = header.options;
  o.backend = BackendFromCode(stored.backend_code, path);
  if (stored.task_code > 1) {
    throw std::runtime_error(path + ": corrupt: unknown task code " + std::to_string(stored.task_code));
  }
  header.task = stored.task_code == 0 ? ForestTask::kClassification : ForestTask::kRegression;
  if (stored.importance > 1) {
    throw std::runtime_error(path + ": corrupt: compute_importance is " + std::to_string(stored.importance));
  }
  o.compute_importance = stored.importance == 1;
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": corrupt options: " + e.what());
  }
  if (header.n_features < 1)
    throw std::runtime_error(path + ": corrupt: " + std::to_string(header.n_features) + " features");
  const bool classification = header.task == ForestTask::kClassification;
  if (classification ? header.n_classes < 2 : header.n_classes != 0) {
    throw std::runtime_error(path + ": corrupt: " + std::to_string(header.n_classes) + " classes for " +
                             ToString(header.task));
  }
  return header;
}

}  // namespace

// The checks run in the file's order (magic, version, size, checksum, then
// the header's values), so each error names the first thing wrong.
ForestFileHeader DecodeForestFile(std::string bytes, const std::string& path, std::string* payload) {
  CheckMagic(bytes, path);
  const StoredHeader stored = ReadStoredHeader(bytes, path);
  CheckAndStripChecksum(stored.payload_size, path, &bytes);
  const ForestFileHeader header = DecodeStoredHeader(stored, path);
  *payload = bytes.substr(kForestFileHeaderBytes);
  return header;
}

}  // namespace agpush::learning::internal
