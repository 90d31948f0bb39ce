#pragma once
/// @file
/// Content keys (datasets, scenarios, feature caches, descriptor names) are
/// FNV-1a: identity, not security. Seeds are base/random.h's.

#include <cstdint>
#include <string>

namespace agpush::base {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ULL;

/// 64-bit FNV-1a over bytes, continuing from `state` (so that hashing the
/// parts of a text in order gives the hash of the whole).
std::uint64_t Fnv1a64(const std::string& bytes, std::uint64_t state = kFnv1a64Offset);

/// Fnv1a64 as 16 lower-case hex digits.
std::string ContentHash(const std::string& bytes);

/// ContentHash of the concatenation of everything added, without holding it.
class ContentHasher {
 public:
  void Add(const std::string& bytes) { state_ = Fnv1a64(bytes, state_); }
  std::string Hex() const;

 private:
  std::uint64_t state_ = kFnv1a64Offset;
};

}  // namespace agpush::base
