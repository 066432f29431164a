#pragma once

// Pre-integrated classification (Engel, Kraus & Ertl 2001): a 2D table of the colour and
// opacity of a ray segment whose data value runs linearly from s_f (front) to s_b (back),
// built from a 1D table in O(n²) with prefix integrals.
//
// Model: extinction τ(s) = −ln(1 − α(s)) per reference length and colour c(s) are linear
// between the 1D table's entries (entry i at s_i = i / (n − 1)). For a segment of d reference
// lengths with s running linearly from s_f to s_b:
//   opacity  α = 1 − exp(−d · τ̄),   τ̄ = (T(s_b) − T(s_f)) / (s_b − s_f),   T(s) = ∫₀ˢ τ
//   colour   C = α · (K(s_b) − K(s_f)) / (T(s_b) − T(s_f)),              K(s) = ∫₀ˢ τ c
// (the opacity is exact; the colour is the extinction-weighted mean colour, exact when the
// colour or the extinction is constant across the segment, and never above α). s_f = s_b
// takes the limits τ(s), c(s). Entries are premultiplied RGBA.
//
// So colour = (∫ c τ / ∫ τ) · α: the segment's light is not attenuated by the segment itself
// (no self-attenuation; the full emission-absorption integral ∫ c τ exp(−∫τ) ds would be
// smaller where opacity rises within the segment). It is the same approximation as
// post-classified compositing of one sample per step, with the segment's mean colour, and the
// one the ray caster's tests integrate numerically (tests/renderer/raycast_test.cpp).

#include "depthcue/renderer/transfer_function.hpp"

#include <cstddef>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace depthcue::renderer {

// Opacities are clamped below 1 so τ stays finite (an opaque entry still reaches α > 0.99999).
inline constexpr double kMaxEntryAlpha = 0.999999;

struct PreintegrationTable {
  std::size_t size = 0;        // n: the table is n × n
  double segmentLength = 1.0;  // d, in reference lengths
  std::vector<glm::vec4> rgba; // index = front + n · back; premultiplied colour, opacity

  const glm::vec4& at(std::size_t front, std::size_t back) const {
    return rgba[front + size * back];
  }
};

// Throws InputError when the table is empty or segmentLength is not positive.
PreintegrationTable buildPreintegrationTable(const TransferFunctionTable& table,
                                             double segmentLength);

} // namespace depthcue::renderer
