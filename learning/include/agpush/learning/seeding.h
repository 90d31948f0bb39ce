#pragma once
/// @file
/// Seeds for cross-validation: every fold assignment and every forest fit
/// gets its own seed, derived from the master seed and its coordinates with
/// splitmix64, so results do not depend on which thread runs what, or in
/// which order.

#include "agpush/base/hash.h"
#include "agpush/base/random.h"

#include <cstdint>
#include <string>

namespace agpush::learning {

/// splitmix64 lives in agpush::base (base/random.h); this name keeps working.
using base::SplitMix64;

/// A stable 64-bit key for a name (base::Fnv1a64), e.g. a descriptor name for
/// RunRepeatedCv's fit_key: each descriptor's forests draw other random
/// numbers, on the same folds.
inline std::uint64_t FitKey(const std::string& name) { return base::Fnv1a64(name); }

/// The seed of the fold assignment of one trial. It does not depend on the
/// descriptor, so that every descriptor is evaluated on the same folds.
std::uint64_t FoldSeed(std::uint64_t seed, int trial);

/// The seed of the forest fit on (trial, fold). The whole-dataset importance
/// fit uses trial = fold = -1.
std::uint64_t FitSeed(std::uint64_t seed, std::uint64_t fit_key, int trial, int fold);

}  // namespace agpush::learning
