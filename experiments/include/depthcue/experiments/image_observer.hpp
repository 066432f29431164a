#pragma once

// The image-computable observer (`depthcue run --observer image`): it answers from the pixels
// the display puts into each of its two eyes, never from the stimulus parameters, so it can
// predict which display lets people do a task. It answers the two experiments whose cue is
// well defined, rotating-cylinder and depth-discrimination.
//
// What its eyes see, per exposure frame (eyeImagesOf): on the light field, the viewer
// simulator's image of the screen for each eye (1 mm per pixel), the eyes eyeSeparationMm
// apart about the design viewer, the head moving sideways at headSpeedMmPerS and passing the
// design viewer half-way between the first and the last frame; on the stereo monitor, its left and
// right images (each eye's image through ideal glasses, without crosstalk; the display's own eye
// separation made them); on the 2D monitor, its one image in both eyes.
// Shifts are measured in pixels (analysis/image_shift.hpp) and turned into visual angles
// with the screen's pixel pitch and the viewing distance (small-angle: pitch / distance).
//
// Rotating cylinder. Every pair of consecutive frames gives, per block of about 1.5° (the
// power of two nearest to it in pixels wide, half that high; blocks overlap by half their
// width, rows of blocks do not overlap, over the lit part of the images; weighted by their
// smallest correlation peak, left out below 0.2: docs/image-observers.md), the block's
// horizontal motion (each eye's frame-to-frame shift, averaged over the eyes, as a velocity)
// and its disparity (right eye against left in the earlier frame; negative = crossed = in
// front of the screen). Phase correlation returns the shift of the layer that dominates a
// block, so in the depth-obliviously rendered (X-ray, MIP) cylinder a block carries the
// motion and the disparity of the same layer. Two cues:
//   disparity cue  vNear − vFar: the mean velocity of blocks with crossed disparity minus
//                  that of blocks with uncrossed disparity, each disparity first perturbed
//                  by N(0, disparityNoiseArcsec²);
//   speed cue      sRight − sLeft: the mean speed of right-moving blocks minus that of
//                  left-moving ones (perspective makes the near surface faster).
// Each difference of two speeds gets comparison noise N(0, (w·mean of the two)²·2), w the
// speed Weber fraction, and is divided by that noise's SD (a cue with no block in one of its
// groups counts 0); the decision is the sign of the sum of the two: positive answers "right" (the
// near side moves right). Without binocular disparity (2D monitor) the blocks' disparities are
// zero, the split is the noise's alone and the disparity cue carries nothing; in orthographic
// projection the two layers' speeds are equal and the speed cue carries nothing either.
//
// Depth discrimination. The first and the last exposure frame are read (the scene is static
// and the head moves at constant speed, so frames between add nothing): in each eye image the
// two rectangles' horizontal centroids (twoShapeCentroidsX). Relative disparity Δd =
// disparity(left rectangle) − disparity(right rectangle), averaged over the two frames; with
// head motion, relative parallax Δp = (shift of left − shift of right over the exposure,
// averaged over the eyes) × sign(head speed). A nearer rectangle has the more crossed
// disparity and moves against the head, so Δd < 0 and Δp < 0 both say "left". Each gets
// N(0, disparityNoiseArcsec²); the answer is the sign of their sum.
//
// Noise is set once for every display, in the protocol's <image-observer> (or the defaults):
// disparityNoiseArcsec = 30 from human stereoacuity (Coutant & Westheimer 1993, Ophthalmic
// Physiol. Opt. 13:3–7: about 80 % of adults reach 30 arcsec or better), speedWeberFraction =
// 0.07 from speed discrimination (De Bruyn & Orban 1988, Vision Res. 28:1323–1335: Weber
// fractions of about 7 % over 4–64 °/s).
//
// Every trial draws from Random(deriveTrialSeed(observerSeed, trial index)), observerSeed =
// deriveStreamSeed(<image-observer seed>, FNV-1a 64 of the subject id): the disparity noise of
// the blocks in order, then the two cues' noise; a tie (no evidence at all) is a coin flip
// from the same generator. The observer measures no reaction time (the rows leave it empty).

#include "depthcue/analysis/grey_image.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/grey_of.hpp"
#include "depthcue/experiments/observer.hpp"
#include "depthcue/renderer/frame_images.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::experiments {

// One frame as the observer's two eyes see it, grey (Rec. 709 luma, 0 … 1), and what turns
// its pixel shifts into visual angles.
struct EyeImages {
  analysis::GreyImage left;
  analysis::GreyImage right;
  double pixelPitchMm = 0.0;      // on the screen plane
  double viewingDistanceMm = 0.0; // eyes to the screen plane
};

// The eyes' images of a presented frame; the eyes sit at eyeCentreMm ∓ eyeSeparationMm / 2
// along x (used by the light field only). Throws StateError when the frame is not of the
// display's kind.
EyeImages eyeImagesOf(const protocols::DisplayDescription& display,
                      const renderer::PresentedFrame& frame, const glm::dvec3& eyeCentreMm,
                      double eyeSeparationMm);

// What the observer measured for its last answer.
struct ImageEvidence {
  std::size_t samples = 0;   // cylinder: block measurements; depth: frames with both shapes
  double disparityCue = 0.0; // cylinder: vNear − vFar (arcsec/s); depth: Δd (arcsec)
  double speedCue = 0.0;     // cylinder: sRight − sLeft (arcsec/s)
  double parallaxCue = 0.0;  // depth: Δp (arcsec)
  double decision = 0.0;     // the noisy sum; > 0 answers "right"
  bool guessed = false;      // no evidence: a coin flip
};

class ImageObserver final : public Observer {
public:
  // Throws InputError "--observer image answers rotating-cylinder and depth-discrimination,
  // not 'branch-counting'" for another experiment.
  ImageObserver(const protocols::Protocol& protocol, std::string subjectId);

  std::string description() const override;
  void showScreen(ScreenKind, std::string_view) override {}
  bool watchesFrames() const override { return true; }
  void seeFrame(const renderer::PresentedFrame& frame, double exposureTimeS) override;
  std::optional<Answer> answer(const ObserverQuestion& question) override;

  const ImageEvidence& lastEvidence() const { return evidence_; }
  std::uint64_t observerSeed() const { return observerSeed_; }
  // Where the eyes' centre is at a time of the exposure.
  glm::dvec3 eyeCentreMm(double exposureTimeS) const;

private:
  ImageEvidence cylinderEvidence(Random& random);
  ImageEvidence depthEvidence(Random& random) const;

  protocols::DisplayDescription display_;
  protocols::ImageObserverDefinition definition_;
  std::string experiment_;
  std::string subjectId_;
  double midExposureS_ = 0.0; // the head passes the design viewer here
  std::uint64_t observerSeed_ = 0;
  // This trial's frames: the cylinder keeps the previous one's eye images and the block
  // measurements; depth discrimination keeps the first and the last frame's eye images.
  std::optional<EyeImages> previous_;
  double previousTimeS_ = 0.0;
  std::optional<EyeImages> first_;
  std::optional<EyeImages> last_;
  int framesPerExposure_ = 0; // what the protocol's duration gives at the display's rate
  int framesSeen_ = 0;        // in this trial
  struct Sample {
    double velocityArcsecPerS;
    double disparityArcsec;
    double weight;
  };
  std::vector<Sample> samples_;
  ImageEvidence evidence_;
};

} // namespace depthcue::experiments
