#pragma once
/// @file Deterministic, platform-independent random numbers for the synthetic world.
///
/// The standard library's engines are portable but its distributions
/// (std::normal_distribution, std::uniform_real_distribution, ...) are
/// implementation-defined, so the same seed would give a different world under
/// libstdc++ and libc++. Tests and benchmarks compare numbers across machines, so the
/// few distributions the world needs are defined here.

#include <cmath>
#include <cstdint>

namespace tcap {

/// SplitMix64 finaliser: a bijective mix of 64 bits. Used to derive independent streams
/// from (seed, frame, view, ...) so a frame's noise does not depend on which frames were
/// generated before it.
inline uint64_t MixBits(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Combines a seed with a stream key (order-sensitive).
inline uint64_t MixSeed(uint64_t seed, uint64_t key) { return MixBits(seed ^ MixBits(key + 0x632be59bd9b4e019ULL)); }

/// xoshiro256** (Blackman & Vigna) with the distributions the synthetic detector uses.
class SyntheticRng {
 public:
  /// Seeds the four state words from SplitMix64 of `seed` (never all zero).
  explicit SyntheticRng(uint64_t seed) {
    for (uint64_t& s : state_) s = seed = MixBits(seed);
  }

  /// Next raw 64-bit output.
  uint64_t Next() {
    const uint64_t result = Rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = Rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n) for n > 0.
  int Below(int n) { return static_cast<int>(Uniform() * n); }
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }

  /// Standard normal deviate (Box-Muller; the second value of each pair is kept).
  double Gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]: log() stays finite
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    constexpr double kTwoPi = 6.283185307179586;
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

  /// Poisson deviate by Knuth's product method: exact and fast for the small means
  /// (false positives per joint and view) it is used with.
  int Poisson(double mean) {
    if (mean <= 0) return 0;
    const double limit = std::exp(-mean);
    int k = 0;
    for (double p = Uniform(); p > limit; p *= Uniform()) ++k;
    return k;
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  uint64_t state_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace tcap
