#pragma once
/// @file
/// Seeds for cross-validation: every fold assignment and every forest fit
/// gets its own seed, derived from the master seed and its coordinates with
/// splitmix64, so results do not depend on which thread runs what, or in
/// which order.

#include <cstdint>
#include <string>

namespace agpush::learning {

/// One step of splitmix64 (Steele, Lea, Flood 2014): a bijective mixer whose
/// outputs for consecutive inputs are statistically independent.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A stable 64-bit key for a name (FNV-1a), e.g. a descriptor name for
/// RunRepeatedCv's fit_key: each descriptor's forests draw other random
/// numbers, on the same folds.
std::uint64_t FitKey(const std::string& name);

/// The seed of the fold assignment of one trial. It does not depend on the
/// descriptor, so that every descriptor is evaluated on the same folds.
std::uint64_t FoldSeed(std::uint64_t seed, int trial);

/// The seed of the forest fit on (trial, fold). The whole-dataset importance
/// fit uses trial = fold = -1.
std::uint64_t FitSeed(std::uint64_t seed, std::uint64_t fit_key, int trial, int fold);

}  // namespace agpush::learning
