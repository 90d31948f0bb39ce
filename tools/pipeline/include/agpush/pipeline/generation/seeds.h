#pragma once
/// @file
/// Per-sample seeds by construction: sample i's randomness depends only on
/// (master seed, i), never on thread count, shard or order of completion.

#include "agpush/base/random.h"

#include <cstdint>
#include <string>

namespace agpush::pipeline {

using base::SplitMix64;

/// The seed formulas are base/random.h's; these names keep working.
using base::SampleSeed;
using base::SubSeed;

/// The purposes a sample's seed is split into.
constexpr std::uint64_t kSetupStream = 1;       ///< object, pose, start pose, push parameters
constexpr std::uint64_t kTrackerStream = 2;     ///< tracker position noise
constexpr std::uint64_t kDepthNoiseStream = 3;  ///< depth noise of the rendered image
constexpr std::uint64_t kRandomLineStream = 4;  ///< the `random` category's line (offset, height, direction)
constexpr std::uint64_t kDistractorStream = 6;  ///< clutter: how many, which, where
constexpr std::uint64_t kPlanRandomStream = 5;  ///< plan-eval: the random baseline's candidate (then + goal index)
constexpr std::uint64_t kProceduralStream = 7;  ///< a procedural object's dimensions and density

}  // namespace agpush::pipeline
