#include "depthcue/core/random.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

using depthcue::Random;

// Reference outputs of xoshiro256** computed by hand-checkable construction: the state is
// seeded by SplitMix64, whose first outputs for seed 0 are published by its author
// (0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F, 0xF88BB8A8724C81EC).
TEST_CASE("mix64 reproduces SplitMix64's published outputs for seed 0") {
  std::uint64_t s = 0;
  const std::array<std::uint64_t, 4> expected = {0xE220A8397B1DCDAFULL, 0x6E789E6AA1B965F4ULL,
                                                 0x06C45D188009454FULL, 0xF88BB8A8724C81ECULL};
  for (std::uint64_t e : expected) {
    CHECK(depthcue::mix64(s) == e);
    s += 0x9E3779B97F4A7C15ULL;
  }
}

TEST_CASE("xoshiro256** steps its state exactly as the reference algorithm") {
  // An independent transcription of the reference next(), applied to the state that the
  // constructor must derive from seed 0 (the four SplitMix64 outputs above).
  std::array<std::uint64_t, 4> s = {0xE220A8397B1DCDAFULL, 0x6E789E6AA1B965F4ULL,
                                    0x06C45D188009454FULL, 0xF88BB8A8724C81ECULL};
  auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  Random random(0);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t expected = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    REQUIRE(random.next() == expected);
  }
}

TEST_CASE("the first outputs for seed 42 stay fixed across builds") {
  // Golden values: a change here means every stored stimulus would change.
  Random random(42);
  CHECK(random.next() == 0x15780B2E0C2EC716ULL);
  CHECK(random.next() == 0x6104D9866D113A7EULL);
  CHECK(random.next() == 0xAE17533239E499A1ULL);
  Random bounded(42);
  CHECK(bounded.below(10) == 0);
  CHECK(bounded.below(1000000007ULL) == 378980253);
}

TEST_CASE("uniform reals lie in [0, 1) and have the right mean") {
  Random random(7);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  // Standard error of the mean of U(0,1) is 1/sqrt(12 n) ≈ 6.5e-4; allow 5 of them.
  CHECK(sum / n == Approx(0.5).margin(5 * 6.5e-4));
}

TEST_CASE("uniform reals in [low, high) never return high, even where rounding reaches it") {
  // With one ulp between low and high, low + (high - low) u rounds to high for u > 1/2.
  const double cases[][2] = {
      {1.0, 1.0 + 0x1p-52}, {1e16, 1e16 + 2.0}, {-0x1p-1074, 0.0}, {-1.0 - 0x1p-52, -1.0}};
  for (const auto& c : cases) {
    Random random(3);
    for (int i = 0; i < 1000; ++i) {
      const double x = random.uniform(c[0], c[1]);
      REQUIRE(x >= c[0]);
      REQUIRE(x < c[1]);
    }
  }
  // An ordinary range is unchanged: low + (high - low) u exactly.
  Random a(11);
  Random b(11);
  for (int i = 0; i < 1000; ++i) {
    const double u = b.uniform();
    CHECK(a.uniform(-3.0, 5.0) == -3.0 + 8.0 * u);
  }
}

TEST_CASE("integers in a range cover every value evenly and never leave it") {
  Random random(11);
  std::array<int, 7> counts{};
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const auto v = random.integer(-3, 3);
    REQUIRE(v >= -3);
    REQUIRE(v <= 3);
    ++counts[static_cast<std::size_t>(v + 3)];
  }
  for (int c : counts) {
    // Expected 10000 each, binomial SD ≈ 93; allow 5 SD.
    CHECK(std::abs(c - 10000) < 5 * 93);
  }
}

TEST_CASE("a shuffle is a permutation and depends only on the seed") {
  std::vector<int> a(50);
  std::iota(a.begin(), a.end(), 0);
  std::vector<int> b = a;
  Random ra(5);
  Random rb(5);
  ra.shuffle(std::span<int>(a));
  rb.shuffle(std::span<int>(b));
  CHECK(a == b);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(50);
  std::iota(identity.begin(), identity.end(), 0);
  CHECK(sorted == identity);
  CHECK(a != identity);
}

TEST_CASE("trial seeds differ between trials and sessions and are reproducible") {
  CHECK(depthcue::deriveTrialSeed(1, 0) == depthcue::deriveTrialSeed(1, 0));
  CHECK(depthcue::deriveTrialSeed(1, 0) != depthcue::deriveTrialSeed(1, 1));
  CHECK(depthcue::deriveTrialSeed(1, 0) != depthcue::deriveTrialSeed(2, 0));
  CHECK(depthcue::deriveStreamSeed(9, 1) != depthcue::deriveStreamSeed(9, 2));
}

TEST_CASE("normal deviates have mean 0 and variance 1") {
  Random random(3);
  double sum = 0.0;
  double sumSq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = random.normal();
    sum += z;
    sumSq += z * z;
  }
  CHECK(sum / n == Approx(0.0).margin(5.0 / std::sqrt(n)));
  CHECK(sumSq / n == Approx(1.0).margin(5.0 * std::sqrt(2.0 / n)));
}

TEST_CASE("draws outside their domain name the call and the reason, in every build type") {
  depthcue::Random random(7);
  CHECK_THROWS_WITH(random.below(0), "Random::below: the bound must be > 0");
  CHECK_THROWS_WITH(random.integer(3, 2), "Random::integer: low must not exceed high");
  CHECK(random.integer(5, 5) == 5);
}
