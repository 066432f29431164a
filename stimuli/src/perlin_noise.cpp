#include "depthcue/stimuli/perlin_noise.hpp"

#include <array>
#include <cmath>

namespace depthcue::stimuli {

namespace {

// The permutation of Perlin's paper (a fixed shuffle of 0..255).
constexpr std::array<std::uint8_t, 256> kPermutation = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103,
    30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,
    197, 62,  94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174,
    20,  125, 136, 171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166, 77,  146, 158, 231,
    83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,  245, 40,  244, 102, 143,
    54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,  18,  169, 200, 196,
    135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250, 124,
    123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,
    182, 189, 28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101,
    155, 167, 43,  172, 9,   129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185,
    112, 104, 218, 246, 97,  228, 251, 34,  242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,
    51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,  181, 199, 106, 157, 184, 84,  204, 176,
    115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114, 67,  29,  24,  72,  243,
    141, 128, 195, 78,  66,  215, 61,  156, 180};

// The reference doubles the table (p[i + 256] = p[i]) so sums of two entries index it
// without masking; 512 entries cover every index the algorithm forms.
constexpr std::array<int, 512> makeDoubled() {
  std::array<int, 512> table{};
  for (int i = 0; i < 512; ++i) {
    table[static_cast<std::size_t>(i)] = kPermutation[static_cast<std::size_t>(i & 255)];
  }
  return table;
}
constexpr std::array<int, 512> kP = makeDoubled();

inline double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

inline double lerp(double t, double a, double b) {
  return a + t * (b - a);
}

// The low 4 bits of the hash pick one of 12 edge directions of the cube (4 repeated).
inline double grad(int hash, double x, double y, double z) {
  const int h = hash & 15;
  const double u = h < 8 ? x : y;
  const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

inline int p(int index) {
  return kP[static_cast<std::size_t>(index)];
}

} // namespace

double perlinFade(double t) {
  return fade(t);
}

double perlinGrad(int hash, double x, double y, double z) {
  return grad(hash, x, y, z);
}

int perlinPermutation(int index) {
  return kPermutation[static_cast<std::size_t>(index & 255)];
}

namespace {

// floor(x) mod 256 in [0, 255]; fmod is exact and keeps the sign, and & 255 of a negative
// value in two's complement is its residue, as for the unreduced floor. A non-finite input
// (only reachable through the API) gets cube 0 and a NaN result, not undefined behaviour.
int latticeIndex(double floorValue) {
  const double reduced = std::isfinite(floorValue) ? std::fmod(floorValue, 256.0) : 0.0;
  return static_cast<int>(static_cast<long long>(reduced) & 255);
}

} // namespace

double perlinNoise(double x, double y, double z) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const double fz = std::floor(z);
  // The unit cube holding the point, wrapped to the table (floor is exact in IEEE 754). The
  // noise has period 256, so the floor is first reduced exactly with fmod into (-256, 256):
  // casting a floor beyond the range of long long (x = 1e30) would be undefined behaviour.
  const int X = latticeIndex(fx);
  const int Y = latticeIndex(fy);
  const int Z = latticeIndex(fz);
  x -= fx;
  y -= fy;
  z -= fz;
  const double u = fade(x);
  const double v = fade(y);
  const double w = fade(z);
  const int A = p(X) + Y;
  const int AA = p(A) + Z;
  const int AB = p(A + 1) + Z;
  const int B = p(X + 1) + Y;
  const int BA = p(B) + Z;
  const int BB = p(B + 1) + Z;
  return lerp(
      w,
      lerp(v, lerp(u, grad(p(AA), x, y, z), grad(p(BA), x - 1, y, z)),
           lerp(u, grad(p(AB), x, y - 1, z), grad(p(BB), x - 1, y - 1, z))),
      lerp(v, lerp(u, grad(p(AA + 1), x, y, z - 1), grad(p(BA + 1), x - 1, y, z - 1)),
           lerp(u, grad(p(AB + 1), x, y - 1, z - 1), grad(p(BB + 1), x - 1, y - 1, z - 1))));
}

double fractalNoise(double x, double y, double z, const FractalParams& params) {
  double sum = 0.0;
  double amplitude = 1.0;
  double scale = 1.0;
  for (int k = 0; k < params.octaves; ++k) {
    sum += amplitude * perlinNoise(x * scale, y * scale, z * scale);
    amplitude *= params.gain;
    scale *= params.lacunarity;
  }
  return sum;
}

double fractalAmplitude(const FractalParams& params) {
  double sum = 0.0;
  double amplitude = 1.0;
  for (int k = 0; k < params.octaves; ++k) {
    sum += std::fabs(amplitude);
    amplitude *= params.gain;
  }
  return sum;
}

} // namespace depthcue::stimuli
