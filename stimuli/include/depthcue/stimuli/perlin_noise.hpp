#pragma once

// Ken Perlin's improved noise (Perlin 2002, "Improving Noise", SIGGRAPH), 3D, with the fixed
// 256-entry permutation of the paper and the 12-direction gradient selection of his reference
// Java ImprovedNoise. Only +, −, × and floor are used, so every value is bit-identical on any
// IEEE 754 machine (the module is compiled with -ffp-contract=off: no fused multiply-adds).

#include <cstdint>

namespace depthcue::stimuli {

// Improved noise at (x, y, z); 0 at every integer lattice point, period 256 along each axis,
// observed range about [−1.04, 1.04]. Matches the reference: noise(3.14, 42, 7) =
// 0.13691995878400012.
double perlinNoise(double x, double y, double z);

// The reference's building blocks, exposed so that tests can evaluate a point step by step.
double perlinFade(double t);                               // 6t⁵ − 15t⁴ + 10t³
double perlinGrad(int hash, double x, double y, double z); // the reference grad()
int perlinPermutation(int index);                          // P[index & 255]

// Fractal sum ("fBm"): Σ_{k<octaves} gain^k · noise(lacunarity^k · p).
struct FractalParams {
  int octaves = 1;
  double lacunarity = 2.0;
  double gain = 0.5;
};
double fractalNoise(double x, double y, double z, const FractalParams& params);
// Σ_{k<octaves} |gain|^k: dividing the fractal sum by it keeps it in the range of one octave.
double fractalAmplitude(const FractalParams& params);

} // namespace depthcue::stimuli
