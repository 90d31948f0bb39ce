#include "agpush/base/hash.h"

#include <cstdio>

namespace agpush::base {

std::uint64_t Fnv1a64(const std::string& bytes, std::uint64_t state) {
  std::uint64_t hash = state;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

namespace {
std::string Hex16(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(value));
  return buf;
}
}  // namespace

std::string ContentHash(const std::string& bytes) { return Hex16(Fnv1a64(bytes)); }

std::string ContentHasher::Hex() const { return Hex16(state_); }

}  // namespace agpush::base
