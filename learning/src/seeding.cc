#include "agpush/learning/seeding.h"

namespace agpush::learning {
namespace {

// Domain tags keep fold seeds and fit seeds apart even for equal arguments.
constexpr std::uint64_t kFoldTag = 0x666f6c6473ULL;  // "folds"
constexpr std::uint64_t kFitTag = 0x666974ULL;       // "fit"

std::uint64_t Combine(std::uint64_t state, std::uint64_t value) { return SplitMix64(state ^ SplitMix64(value)); }

}  // namespace

std::uint64_t FitKey(const std::string& name) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t FoldSeed(std::uint64_t seed, int trial) {
  return Combine(Combine(kFoldTag, seed), static_cast<std::uint64_t>(static_cast<std::int64_t>(trial)));
}

std::uint64_t FitSeed(std::uint64_t seed, std::uint64_t fit_key, int trial, int fold) {
  std::uint64_t state = Combine(kFitTag, seed);
  state = Combine(state, fit_key);
  state = Combine(state, static_cast<std::uint64_t>(static_cast<std::int64_t>(trial)));
  return Combine(state, static_cast<std::uint64_t>(static_cast<std::int64_t>(fold)));
}

}  // namespace agpush::learning
