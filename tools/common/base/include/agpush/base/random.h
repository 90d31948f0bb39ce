#pragma once
/// @file
/// All of agpush's randomness: how seeds are derived and the generators that
/// draw from them (after Drake's common/random.h). Seeds are derived from a
/// master seed and coordinates (sample index, purpose, trial, fold, tree) by
/// splitmix64, so that results never depend on thread count, order of
/// completion or sharding. The four derivation formulas below are kept as
/// they were first written, each under its own name: changing any of them
/// would change every dataset and model already made.
///
/// The generators are written from their published definitions, so that a
/// seed gives the same numbers with every standard library (std::*_distribution
/// is implementation-defined and is not used for anything that reaches a file).

#include <cmath>
#include <cstdint>
#include <random>

namespace agpush::base {

/// One step of splitmix64 (Steele, Lea, Flood 2014): a bijective mixer whose
/// outputs for consecutive inputs are statistically independent.
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Mixes `value` into `state`: the seed of a coordinate below `state`
/// (resting poses, CV folds and fits).
constexpr std::uint64_t CombineSeed(std::uint64_t state, std::uint64_t value) {
  return SplitMix64(state ^ SplitMix64(value));
}

/// The seed of sample `index` of a dataset generated with `master_seed`.
constexpr std::uint64_t SampleSeed(std::uint64_t master_seed, std::int64_t index) {
  return SplitMix64(SplitMix64(master_seed) ^ static_cast<std::uint64_t>(index));
}

/// An independent stream of a sample seed for one purpose (setup sampling,
/// tracker noise, depth noise...), so that adding a draw to one purpose never
/// shifts the others.
constexpr std::uint64_t SubSeed(std::uint64_t sample_seed, std::uint64_t purpose) {
  return SplitMix64(sample_seed + SplitMix64(purpose));
}

/// The seed of tree `tree` of a forest grown with `seed`.
constexpr std::uint64_t TreeSeed(std::uint64_t seed, int tree) {
  constexpr std::uint64_t kTreeTag = 0x74726565ULL;  // "tree"
  return SplitMix64(SplitMix64(seed ^ kTreeTag) ^ SplitMix64(static_cast<std::uint64_t>(tree)));
}

/// The top 53 bits of a draw as a double in [0, 1).
constexpr double UnitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// A splitmix64 stream: the seed advanced by the golden gamma per draw. Cheap
/// to seed (one word), so one per tree.
class SplitMixStream {
 public:
  explicit SplitMixStream(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    const std::uint64_t out = SplitMix64(state_);
    state_ += 0x9e3779b97f4a7c15ULL;
    return out;
  }
  /// Uniform in [0, bound), 1 <= bound < 2^32: Lemire's multiply-and-reject
  /// (ACM TOMACS 2019), exact and the same on every platform.
  std::uint32_t Below(std::uint32_t bound) {
    std::uint64_t product = (Next() >> 32) * bound;
    std::uint32_t low = static_cast<std::uint32_t>(product);
    if (low < bound) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(0u - bound) % bound;
      while (low < threshold) {
        product = (Next() >> 32) * bound;
        low = static_cast<std::uint32_t>(product);
      }
    }
    return static_cast<std::uint32_t>(product >> 32);
  }

 private:
  std::uint64_t state_;
};

/// xoshiro256+ (Blackman & Vigna 2018), its state filled from one word by a
/// splitmix64 stream as its authors advise: ~1 ns a draw, for the hundreds of
/// thousands of deviates of a depth image. Its lowest bits are its weak ones;
/// use the top bits.
class Xoshiro256Plus {
 public:
  explicit Xoshiro256Plus(std::uint64_t seed) {
    SplitMixStream fill(seed);
    for (auto& word : s_) word = fill.Next();
  }
  std::uint64_t Next() {
    const std::uint64_t result = s_[0] + s_[3];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = (s_[3] << 45) | (s_[3] >> 19);
    return result;
  }
  double Uniform() { return UnitInterval(Next()); }

 private:
  std::uint64_t s_[4];
};

/// Standard normal deviates by Box–Muller over mt19937_64's raw output, in
/// pairs (cos, then the spare sin).
class BoxMullerNormal {
 public:
  explicit BoxMullerNormal(std::uint64_t seed) : engine_(seed) {}
  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kTwoPi = 6.283185307179586476925;
    const double u1 = 1.0 - UnitInterval(engine_());  // (0, 1]
    const double u2 = UnitInterval(engine_());
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace agpush::base
