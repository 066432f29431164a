#pragma once

// What the volume ray caster computes along each ray (plain data, no GL).

#include <cstdint>
#include <optional>
#include <string_view>

namespace depthcue::renderer {

// The study's compositing modes (chapter 4.8–4.10).
enum class CompositingMode {
  XRay,            // Σ colour · Δt · xrayScalePerMm, order independent
  Mip,             // transfer function (or white × value) applied to the maximum value
  Iso,             // first crossing of isoValue, refined by bisection, shaded, opaque
  Dvr,             // front-to-back emission–absorption with early termination
  DvrIsoEveryStep, // DVR whose contributing samples are moved to the nearest iso crossing
  DvrIsoIfClause,  // the same only where the sample exceeds isoValue (study's "if clause")
};

// "xray", "mip", "iso", "dvr", "dvr-iso", "dvr-iso-if".
std::string_view compositingModeName(CompositingMode mode);
std::optional<CompositingMode> parseCompositingMode(std::string_view name);

enum class Classification {
  PostClassified,  // 1D table at the interpolated value, opacity-corrected for the step
  PreIntegrated,   // 2D table of (previous, current) value segments (DVR, DVR+ISO)
  WhiteTimesValue, // no transfer function: colour = white × value (cylinder test)
};

enum class GradientSource {
  Precomputed,   // central differences on the CPU, stored in a second 3D texture
  ShaderValue,   // central differences of the value in the shader (six more samples)
  ShaderOpacity, // central differences of the classified opacity in the shader
};

// Blinn–Phong with a headlight (light from the eye); colour · (ka + kd N·L) + ks (N·H)^n.
struct Lighting {
  bool enabled = true; // DVR, ISO and DVR+ISO only; X-ray and MIP are never shaded
  float ambient = 0.3f;
  float diffuse = 0.6f;
  float specular = 0.3f;
  float shininess = 24.0f;
  // > 0: the lit colour is blended with the unlit one by clamp(|∇| · scale, 0, 1), so samples
  // with ill-defined normals stay unlit (the study's "surfaceness"); 0 turns it off.
  float gradientWeightScalePerMm = 0.0f;
};

// What each pixel holds.
enum class RaycastOutput {
  Colour,             // the composited colour
  FirstHitPositionMm, // Iso: world position of the refined hit in rgb, alpha 1 (0: no hit)
  FirstHitNormal,     // Iso: outward unit normal (towards lower values), world axes
};

struct RaycastOptions {
  CompositingMode mode = CompositingMode::Dvr;
  Classification classification = Classification::PostClassified;
  GradientSource gradient = GradientSource::Precomputed;
  Lighting lighting;
  RaycastOutput output = RaycastOutput::Colour;
  double isoValue = 0.5;               // normalised value
  double stepVoxels = 1.0;             // sample distance in units of the smallest voxel spacing
  double earlyTerminationAlpha = 0.95; // DVR: stop once the accumulated opacity reaches it
  double xrayScalePerMm = 0.01;        // X-ray: weight of one mm of value-1 material
  int bisectionSteps = 6;              // Iso, DVR+ISO: refinement between the last two samples
  bool emptySpaceSkipping = true;
  // Stochastic jittering of ray starts by up to one step, from a seeded noise texture;
  // each view offsets into it by a hash of (seed, view index), so a frame is reproducible.
  bool jitter = false;
  std::uint64_t jitterSeed = 0;
  // Interactive level of detail: a coarser mip level of the volume and a lower resolution
  // (views rendered at this fraction of their size and scaled up).
  int mipLevel = 0;
  double resolutionScale = 1.0;
};

// Validates options a user can set (step > 0, alphas in (0, 1], scale in (0, 1], ...);
// throws InputError naming the field.
void validateRaycastOptions(const RaycastOptions& options);

// The study's interactive level of detail while the user drags: `factor` times the step,
// one mip level coarser per doubling, and 1/factor of the resolution per axis.
RaycastOptions interactiveLevelOfDetail(const RaycastOptions& options, int factor = 2);

} // namespace depthcue::renderer
