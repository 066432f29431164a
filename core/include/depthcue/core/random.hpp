#pragma once

// The one portable random number generator for everything that shapes a stimulus, a trial
// order or a bootstrap sample. Every output is specified here, bit for bit, so the same seed
// gives the same sequence with any compiler and standard library (std::*_distribution does
// not: its algorithms are implementation-defined).
//
// Generator: xoshiro256** (Blackman & Vigna, 2018), seeded through SplitMix64.

#include "depthcue/core/error.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <tuple>
#include <utility>

namespace depthcue {

// SplitMix64's output function: a bijective 64-bit mixer with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Seed of trial `trialIndex` (0-based, counting every trial of the session in run order,
// practice included) in a session seeded with `sessionSeed`:
//   trialSeed = mix64(mix64(sessionSeed) ^ (trialIndex * 0xD1B54A32D192ED03))
// Any one trial can be regenerated from the session seed and its index alone.
constexpr std::uint64_t deriveTrialSeed(std::uint64_t sessionSeed, std::uint64_t trialIndex) {
  return mix64(mix64(sessionSeed) ^ (trialIndex * 0xD1B54A32D192ED03ULL));
}

// A named sub-stream of a seed (e.g. "jitter" vs "noise" of one trial), so independent uses
// of one trial seed do not share numbers: mix64(seed ^ mix64(streamId)).
constexpr std::uint64_t deriveStreamSeed(std::uint64_t seed, std::uint64_t streamId) {
  return mix64(seed ^ mix64(streamId));
}

class Random {
public:
  explicit constexpr Random(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (std::uint64_t& word : state_) {
      word = mix64(s);
      s += 0x9E3779B97F4A7C15ULL;
    }
  }

  // Next 64 random bits.
  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1): the top 53 bits as a multiple of 2^-53 (exact in binary64).
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform in [low, high), low < high. low + (high - low) u can round up to high when u is
  // within an ulp of 1 (e.g. low = -1, high = 0x1p-60); such a draw becomes the largest
  // double below high, so high itself never comes out.
  constexpr double uniform(double low, double high) {
    const double x = low + (high - low) * uniform();
    return x < high || !(low < high) ? x : nextBelow(high);
  }

  // Uniform integer in [0, bound), bound > 0, without modulo bias (Lemire 2019, with the
  // rejection step so every value has exactly the same probability).
  constexpr std::uint64_t below(std::uint64_t bound) {
    if (bound == 0) { // (0 - bound) % bound would divide by zero
      throw StateError("Random::below", "the bound must be > 0");
    }
    auto [high, low] = multiplyWide(next(), bound);
    if (low < bound) {
      const std::uint64_t threshold = (0 - bound) % bound;
      while (low < threshold) {
        std::tie(high, low) = multiplyWide(next(), bound);
      }
    }
    return high;
  }

  // Uniform integer in [low, high], both inclusive.
  constexpr std::int64_t integer(std::int64_t low, std::int64_t high) {
    if (low > high) {
      throw StateError("Random::integer", "low must not exceed high");
    }
    const auto span = static_cast<std::uint64_t>(high) - static_cast<std::uint64_t>(low) + 1;
    if (span == 0) { // the whole 64-bit range
      return static_cast<std::int64_t>(next());
    }
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(low) + below(span));
  }

  // True with probability p (p clamped to [0, 1] by the comparison).
  constexpr bool chance(double p) { return uniform() < p; }

  // Fisher–Yates, from the back: for i = n−1 … 1, swap item i with item below(i + 1).
  template <typename T>
  constexpr void shuffle(std::span<T> items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(below(i));
      using std::swap;
      swap(items[i - 1], items[j]);
    }
  }

  // Standard normal by Marsaglia's polar method. It calls std::log and std::sqrt, so it is
  // reproducible on one C library but not guaranteed bit-identical across C libraries: use it
  // for model observers and bootstraps, never for stimulus geometry.
  double normal() {
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
      u = uniform(-1.0, 1.0);
      v = uniform(-1.0, 1.0);
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    return u * std::sqrt(-2.0 * std::log(s) / s);
  }

private:
  // The largest double below a finite x (std::nextafter is not constexpr in C++20).
  static constexpr double nextBelow(double x) {
    if (x == 0.0) {
      return -std::numeric_limits<double>::denorm_min();
    }
    const auto bits = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0.0 ? bits - 1 : bits + 1);
  }

  // The full 128-bit product a·b as (high, low) words, in portable 32-bit pieces.
  static constexpr std::pair<std::uint64_t, std::uint64_t> multiplyWide(std::uint64_t a,
                                                                        std::uint64_t b) {
    const std::uint64_t aLo = a & 0xFFFFFFFFULL;
    const std::uint64_t aHi = a >> 32;
    const std::uint64_t bLo = b & 0xFFFFFFFFULL;
    const std::uint64_t bHi = b >> 32;
    const std::uint64_t ll = aLo * bLo;
    const std::uint64_t lh = aLo * bHi;
    const std::uint64_t hl = aHi * bLo;
    const std::uint64_t hh = aHi * bHi;
    const std::uint64_t middle = (ll >> 32) + (lh & 0xFFFFFFFFULL) + (hl & 0xFFFFFFFFULL);
    const std::uint64_t high = hh + (lh >> 32) + (hl >> 32) + (middle >> 32);
    const std::uint64_t low = (middle << 32) | (ll & 0xFFFFFFFFULL);
    return {high, low};
  }

  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t state_[4] = {};
};

} // namespace depthcue
