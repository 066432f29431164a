#pragma once

// What the focus-stack commands share: the focus-squares scene and where its squares and
// markers lie, where a camera stands by default, and how a simulated photo is exposed.

#include "depthcue/analysis/focus_stack.hpp"
#include "depthcue/app/args.hpp"
#include "depthcue/experiments/grey_of.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/protocols/protocol.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace depthcue::app {

glm::dvec3 designViewerOf(const protocols::DisplayDescription& display);

// --edges all|vertical|horizontal, `fallback` when not given.
analysis::EdgeSelection edgesOption(Args& args, analysis::EdgeSelection fallback);

// Aperture samples about 3.5 mm apart: K = (A / 3.5 mm)², at least 16, at most `maxSamples`.
// At 25 mm, 18 samples (6 mm apart) moved the HoloVizio model's peaks by up to 60 mm where 48
// and 96 agreed within 1 mm.
int apertureSamplesFor(double apertureMm, int maxSamples);
inline constexpr int kDefaultMaxSamples = 256;

// The charts' colours, colour-blind safe (Okabe and Ito 2008): blue, vermilion, bluish green,
// orange, reddish purple.
inline const std::array<std::string, 5> kSeriesColours{"#0072b2", "#d55e00", "#009e73", "#e69f00",
                                                       "#cc79a7"};

renderer::Image8 exposed(const renderer::ImageF& rgba, double noiseSd, std::uint64_t seed);

// Throws InputError at the protocol's <experiment> when it is not focus-squares.
stimuli::Scene focusSquaresScene(const protocols::Protocol& protocol);

// The squares (closed four-point polylines at one depth) and the four filled markers on the
// screen plane of a scene.
struct SquareLayout {
  std::vector<std::array<glm::dvec3, 4>> squares;
  std::array<glm::dvec3, 4> markers; // top-left, top-right, bottom-right, bottom-left
  double markerHalfMm = 0.0;         // half the markers' diagonal: the farthest a marker reaches
};

// Throws InputError "SOURCE: ..." when the scene has no squares or not four markers.
SquareLayout squareLayoutOf(const stimuli::Scene& scene, const std::string& source);

// The squares as `cameraMm` sees them on the screen plane (labelled sq1, sq2, ...) and the
// markers' centres, into `input`. InputError when the camera is not in front of every square,
// or a projected square comes within 5 mm of a marker (the measuring band and the marker would
// meet).
void placeLayout(const SquareLayout& layout, const glm::dvec3& cameraMm,
                 analysis::FocusStackInput& input);

// A photo's grey values in [0, 1]: the luma of RGB (Rec. 709 weights), or the one channel.
using experiments::greyOf;

} // namespace depthcue::app
