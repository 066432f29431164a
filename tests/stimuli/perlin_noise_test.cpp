#include "depthcue/core/random.hpp"
#include "depthcue/stimuli/perlin_noise.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace depthcue::stimuli;

TEST_CASE("improved noise matches Perlin's reference values") {
  // Values printed by the reference ImprovedNoise (Rosetta Code's task quotes the first).
  CHECK(perlinNoise(3.14, 42, 7) == Approx(0.13691995878400012).margin(1e-12));
  CHECK(perlinNoise(-4.20, 10, 6) == Approx(0.14208000000000043).margin(1e-12));
  CHECK(perlinNoise(-4.20, 10, 0) == Approx(-0.14208000000000043).margin(1e-12));
  CHECK(perlinNoise(0.1, 0.1, 0.1) == Approx(0.1861607143544832).margin(1e-12));
  // In fact bit for bit.
  CHECK(perlinNoise(3.14, 42, 7) == 0.13691995878400012);
}

TEST_CASE("the permutation is the paper's shuffle of 0..255") {
  std::set<int> values;
  for (int i = 0; i < 256; ++i) {
    values.insert(perlinPermutation(i));
  }
  CHECK(values.size() == 256);
  CHECK(*values.begin() == 0);
  CHECK(*values.rbegin() == 255);
  // First, last and a few entries read off the published table.
  CHECK(perlinPermutation(0) == 151);
  CHECK(perlinPermutation(1) == 160);
  CHECK(perlinPermutation(255) == 180);
  CHECK(perlinPermutation(256) == 151); // the table repeats
}

TEST_CASE("fade and grad are the reference building blocks") {
  const double t = 0.75;
  CHECK(perlinFade(t) == 6 * std::pow(t, 5) - 15 * std::pow(t, 4) + 10 * std::pow(t, 3));
  CHECK(perlinFade(0.75) == 0.896484375);
  CHECK(perlinFade(0.0) == 0.0);
  CHECK(perlinFade(1.0) == 1.0);
  CHECK(perlinFade(0.5) == 0.5);
  // hash 69: low bits 5 → u = x, v = z, −u + v.
  CHECK(perlinGrad(69, 3.14, 42, 7) == Approx(3.86).margin(1e-15));
  // The 12 directions (and the 4 repeats 12..15) on the point (1, 10, 100).
  const double expected[16] = {11,  9,  -9,  -11,  101, 99, -99, -101,
                               110, 90, -90, -110, 11,  90, 9,   -110};
  for (int h = 0; h < 16; ++h) {
    CHECK(perlinGrad(h, 1, 10, 100) == expected[h]);
  }
}

TEST_CASE("noise at the cell centre (0.5, 0.5, 0.5) evaluated by hand is -0.25") {
  // Cube (0, 0, 0): A = P[0] + 0 = 151, AA = P[151] = 17, AB = P[152] = 182,
  // B = P[1] = 160, BA = P[160] = 119, BB = P[161] = 248.
  CHECK(perlinPermutation(151) == 17);
  CHECK(perlinPermutation(152) == 182);
  CHECK(perlinPermutation(160) == 119);
  CHECK(perlinPermutation(161) == 248);
  // Corner hashes P[AA], P[BA], P[AB], P[BB], P[AA+1], P[BA+1], P[AB+1], P[BB+1].
  const int hashes[8] = {36, 86, 108, 128, 103, 164, 110, 195};
  const int at[8] = {17, 119, 182, 248, 18, 120, 183, 249};
  for (int i = 0; i < 8; ++i) {
    CHECK(perlinPermutation(at[i]) == hashes[i]);
  }
  // Low 4 bits 4, 6, 12, 0, 7, 4, 14, 3; the corner offsets are ±0.5 in each axis:
  //  (0,0,0) h4  x+z   = 0.5+0.5   =  1      (1,0,0) h6  x−z   = −0.5−0.5 = −1
  //  (0,1,0) h12 y+x   = −0.5+0.5  =  0      (1,1,0) h0  x+y   = −0.5−0.5 = −1
  //  (0,0,1) h7  −x−z  = −0.5+0.5  =  0      (1,0,1) h4  x+z   = −0.5−0.5 = −1
  //  (0,1,1) h14 y−x   = −0.5−0.5  = −1      (1,1,1) h3  −x−y  = 0.5+0.5  =  1
  const double grads[8] = {1, -1, 0, -1, 0, -1, -1, 1};
  const double offsets[8][3] = {{0.5, 0.5, 0.5},   {-0.5, 0.5, 0.5},  {0.5, -0.5, 0.5},
                                {-0.5, -0.5, 0.5}, {0.5, 0.5, -0.5},  {-0.5, 0.5, -0.5},
                                {0.5, -0.5, -0.5}, {-0.5, -0.5, -0.5}};
  for (int i = 0; i < 8; ++i) {
    CHECK(perlinGrad(hashes[i], offsets[i][0], offsets[i][1], offsets[i][2]) == grads[i]);
  }
  // fade(0.5) = 0.5, so the three lerps average the eight corners: −2 / 8.
  const auto lerp = [](double t, double a, double b) { return a + t * (b - a); };
  const double u = 0.5;
  const double value = lerp(u, lerp(u, lerp(u, grads[0], grads[1]), lerp(u, grads[2], grads[3])),
                            lerp(u, lerp(u, grads[4], grads[5]), lerp(u, grads[6], grads[7])));
  CHECK(value == -0.25);
  CHECK(perlinNoise(0.5, 0.5, 0.5) == -0.25);
}

TEST_CASE("noise is 0 at every integer lattice point") {
  for (int x = -300; x <= 300; x += 7) {
    for (int y = -20; y <= 20; y += 3) {
      for (int z = -5; z <= 260; z += 13) {
        REQUIRE(perlinNoise(x, y, z) == 0.0);
      }
    }
  }
}

TEST_CASE("noise repeats every 256 lattice cells") {
  // Dyadic coordinates keep x + 256 − floor(x + 256) exact.
  for (double x = -3.0; x < 3.0; x += 0.375) {
    CHECK(perlinNoise(x + 256.0, 1.625, -2.25) == perlinNoise(x, 1.625, -2.25));
    CHECK(perlinNoise(0.125, x - 512.0, 9.5) == perlinNoise(0.125, x, 9.5));
  }
}

TEST_CASE("noise of coordinates beyond the range of long long is defined by its period") {
  // Doubles of magnitude >= 2^61 are multiples of 256, so they fall on cell 0 of the period.
  for (double big : {0x1p61, 1e30, -1e30, 1e300, -1.7976931348623157e308}) {
    CHECK(perlinNoise(big, 0.5, 0.25) == perlinNoise(0.0, 0.5, 0.25));
    CHECK(perlinNoise(0.75, big, 0.25) == perlinNoise(0.75, 0.0, 0.25));
    CHECK(perlinNoise(0.75, 0.5, big) == perlinNoise(0.75, 0.5, 0.0));
  }
  // 2^51 + 0.5 is exact and 2^51 = 0 mod 256: the same noise as at 0.5.
  CHECK(perlinNoise(0x1p51 + 0.5, 1.25, 2.5) == perlinNoise(0.5, 1.25, 2.5));
  CHECK(perlinNoise(-0x1p51 + 0.5, 1.25, 2.5) == perlinNoise(0.5, 1.25, 2.5));
}

TEST_CASE("noise stays within its known range and is not constant") {
  // The reported maximum of 3D improved noise is ≈ 1.0364; the construction's trivial bound
  // (a convex blend of gradients of magnitude ≤ 2) is 2.
  depthcue::Random rng(12345);
  double low = 0.0;
  double high = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double v =
        perlinNoise(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
    low = std::min(low, v);
    high = std::max(high, v);
  }
  CHECK(low >= -1.04);
  CHECK(high <= 1.04);
  CHECK(low < -0.8);
  CHECK(high > 0.8);
}

TEST_CASE("the fractal sum adds octaves at growing frequency and shrinking amplitude") {
  FractalParams one;
  CHECK(fractalNoise(1.3, 2.7, 0.4, one) == perlinNoise(1.3, 2.7, 0.4));
  FractalParams three{3, 2.0, 0.5};
  const double expected = perlinNoise(1.3, 2.7, 0.4) + 0.5 * perlinNoise(2.6, 5.4, 0.8) +
                          0.25 * perlinNoise(5.2, 10.8, 1.6);
  CHECK(fractalNoise(1.3, 2.7, 0.4, three) == Approx(expected).margin(1e-15));
  CHECK(fractalAmplitude(three) == 1.75);
  FractalParams odd{2, 3.0, 0.25};
  CHECK(fractalNoise(0.3, 0.2, 0.1, odd) ==
        Approx(perlinNoise(0.3, 0.2, 0.1) + 0.25 * perlinNoise(0.9, 0.6, 0.3)).margin(1e-15));
}
