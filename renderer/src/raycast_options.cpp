#include "depthcue/renderer/raycast_options.hpp"

#include "depthcue/core/error.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <utility>

namespace depthcue::renderer {

namespace {

constexpr std::array<std::pair<CompositingMode, std::string_view>, 6> kModeNames{{
    {CompositingMode::XRay, "xray"},
    {CompositingMode::Mip, "mip"},
    {CompositingMode::Iso, "iso"},
    {CompositingMode::Dvr, "dvr"},
    {CompositingMode::DvrIsoEveryStep, "dvr-iso"},
    {CompositingMode::DvrIsoIfClause, "dvr-iso-if"},
}};

} // namespace

std::string_view compositingModeName(CompositingMode mode) {
  for (const auto& [m, name] : kModeNames) {
    if (m == mode) {
      return name;
    }
  }
  return "unknown";
}

std::optional<CompositingMode> parseCompositingMode(std::string_view name) {
  for (const auto& [m, n] : kModeNames) {
    if (n == name) {
      return m;
    }
  }
  return std::nullopt;
}

void validateRaycastOptions(const RaycastOptions& o) {
  if (!(o.stepVoxels > 0.0) || !std::isfinite(o.stepVoxels)) {
    throw InputError(fmt::format("ray casting: step {} voxels must be > 0", o.stepVoxels));
  }
  if (!(o.earlyTerminationAlpha > 0.0 && o.earlyTerminationAlpha <= 1.0)) {
    throw InputError(fmt::format("ray casting: early termination opacity {} must be in (0, 1]",
                                 o.earlyTerminationAlpha));
  }
  if (!(o.isoValue >= 0.0 && o.isoValue <= 1.0)) {
    throw InputError(fmt::format("ray casting: iso value {} must be in [0, 1]", o.isoValue));
  }
  if (!(o.resolutionScale > 0.0 && o.resolutionScale <= 1.0)) {
    throw InputError(
        fmt::format("ray casting: resolution scale {} must be in (0, 1]", o.resolutionScale));
  }
  if (o.mipLevel < 0 || o.mipLevel > 8) {
    throw InputError(fmt::format("ray casting: mip level {} must be in [0, 8]", o.mipLevel));
  }
  if (o.bisectionSteps < 0 || o.bisectionSteps > 32) {
    throw InputError(
        fmt::format("ray casting: bisection steps {} must be in [0, 32]", o.bisectionSteps));
  }
  if (o.classification == Classification::PreIntegrated &&
      (o.mode == CompositingMode::XRay || o.mode == CompositingMode::Mip)) {
    throw InputError(fmt::format("ray casting: mode '{}' has no pre-integrated classification "
                                 "(use post-classification or white x value)",
                                 compositingModeName(o.mode)));
  }
}

RaycastOptions interactiveLevelOfDetail(const RaycastOptions& options, int factor) {
  RaycastOptions out = options;
  out.stepVoxels = options.stepVoxels * factor;
  int level = 0;
  for (int f = factor; f > 1; f /= 2) {
    ++level;
  }
  out.mipLevel = options.mipLevel + level;
  out.resolutionScale = options.resolutionScale / factor;
  return out;
}

} // namespace depthcue::renderer
