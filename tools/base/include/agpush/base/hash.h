#pragma once
/// @file
/// Hashing and seeding by construction: seeds are derived from a master seed
/// and coordinates (sample index, trial, fold, tree) with splitmix64, so that
/// results never depend on thread count, order of completion or sharding;
/// content keys (datasets, scenarios, feature caches, descriptor names) are
/// FNV-1a. Identity, not security.

#include <cstdint>
#include <string>

namespace agpush::base {

/// One step of splitmix64 (Steele, Lea, Flood 2014): a bijective mixer whose
/// outputs for consecutive inputs are statistically independent.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Mixes `value` into `state`: the seed of a coordinate below `state`.
constexpr std::uint64_t CombineSeed(std::uint64_t state, std::uint64_t value) {
  return SplitMix64(state ^ SplitMix64(value));
}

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
