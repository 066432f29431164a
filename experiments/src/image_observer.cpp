#include "depthcue/experiments/image_observer.hpp"

#include "depthcue/analysis/image_shift.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>

namespace depthcue::experiments {

namespace {

constexpr double kArcsecPerRad = 180.0 / std::numbers::pi * 3600.0;
// The light field's simulated eye images sample the screen at 1 mm, finer than its 1.25 mm
// point size, so they resolve what the display can show.
constexpr double kSimulatedPitchMm = 1.0;
// Block size for the cylinder's measurements: about 1.5° of visual angle.
constexpr double kBlockDeg = 1.5;
// Blocks whose correlation peak is below this matched nothing (texture entering or leaving):
// their shifts are left out.
constexpr double kMinimumPeak = 0.2;

// The nearest power of two to `px` in log2, clamped to 8 … 1024.
int powerOfTwoNear(double px) {
  const double exponent = std::round(std::log2(std::max(px, 8.0)));
  return 1 << static_cast<int>(std::clamp(exponent, 3.0, 10.0));
}

// The columns and rows that hold anything brighter than black in any of the images, grown by
// `margin` and kept inside them: the region worth tiling (most of a monitor frame is
// background). Empty (x1 <= x0) when all are black.
struct Bounds {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
Bounds litBounds(std::initializer_list<const analysis::GreyImage*> images, int margin) {
  Bounds b{1 << 30, 1 << 30, -1, -1};
  const analysis::GreyImage& first = **images.begin();
  for (const analysis::GreyImage* image : images) {
    for (int y = 0; y < image->height; ++y) {
      for (int x = 0; x < image->width; ++x) {
        if (image->at(x, y) > 0.5f / 255.0f) {
          b.x0 = std::min(b.x0, x);
          b.x1 = std::max(b.x1, x + 1);
          b.y0 = std::min(b.y0, y);
          b.y1 = std::max(b.y1, y + 1);
        }
      }
    }
  }
  if (b.x1 < 0) {
    return {};
  }
  return {std::max(0, b.x0 - margin), std::max(0, b.y0 - margin),
          std::min(first.width, b.x1 + margin), std::min(first.height, b.y1 + margin)};
}

struct WeightedMean {
  double sum = 0.0;
  double weight = 0.0;
  void add(double value, double w) {
    sum += w * value;
    weight += w;
  }
  double value() const { return weight > 0.0 ? sum / weight : 0.0; }
};

// The difference a − b of two groups' mean speeds with comparison noise, in units of that
// noise's SD. A group without blocks leaves nothing to compare: 0 (the noise is drawn all the
// same, so the draws keep their order). Without noise (Weber fraction 0) a difference counts
// as ±1.
double noisyComparison(const WeightedMean& a, const WeightedMean& b, double weber, Random& random) {
  const double difference = a.value() - b.value();
  const double sd = weber * 0.5 * (std::abs(a.value()) + std::abs(b.value())) * std::numbers::sqrt2;
  const double noisy = difference + sd * random.normal();
  if (!(a.weight > 0.0) || !(b.weight > 0.0)) {
    return 0.0;
  }
  if (sd > 0.0) {
    return noisy / sd;
  }
  return difference == 0.0 ? 0.0 : std::copysign(1.0, difference);
}

} // namespace

EyeImages eyeImagesOf(const protocols::DisplayDescription& display,
                      const renderer::PresentedFrame& frame, const glm::dvec3& eyeCentreMm,
                      double eyeSeparationMm) {
  EyeImages eyes;
  if (const auto* lightField = display.lightField()) {
    if (!frame.lightField) {
      throw StateError("eyeImagesOf", "a light field display needs a light field frame");
    }
    renderer::SimulatorOptions options;
    options.widthPx = static_cast<int>(std::lround(lightField->screenWidthMm / kSimulatedPitchMm));
    options.heightPx =
        static_cast<int>(std::lround(lightField->screenHeightMm / kSimulatedPitchMm));
    const glm::dvec3 half(0.5 * eyeSeparationMm, 0.0, 0.0);
    eyes.left = greyOf(renderer::simulateLightFieldView(*lightField, frame.lightField->views,
                                                        eyeCentreMm - half, options));
    eyes.right = greyOf(renderer::simulateLightFieldView(*lightField, frame.lightField->views,
                                                         eyeCentreMm + half, options));
    eyes.pixelPitchMm = lightField->screenWidthMm / options.widthPx;
    eyes.viewingDistanceMm = eyeCentreMm.z;
    return eyes;
  }
  if (const auto* monitor = display.monitor2d()) {
    if (!frame.monitor) {
      throw StateError("eyeImagesOf", "a 2D monitor needs a monitor frame");
    }
    eyes.left = greyOf(*frame.monitor);
    eyes.right = eyes.left;
    eyes.pixelPitchMm = monitor->widthMm / monitor->widthPx;
    eyes.viewingDistanceMm = monitor->viewingDistanceMm;
    return eyes;
  }
  const auto* stereo = display.stereoMonitor();
  if (!frame.stereo) {
    throw StateError("eyeImagesOf", "a stereo monitor needs a stereo frame");
  }
  eyes.left = greyOf(frame.stereo->left);
  eyes.right = greyOf(frame.stereo->right);
  eyes.pixelPitchMm = stereo->monitor.widthMm / stereo->monitor.widthPx;
  eyes.viewingDistanceMm = stereo->monitor.viewingDistanceMm;
  return eyes;
}

ImageObserver::ImageObserver(const protocols::Protocol& protocol, std::string subjectId)
    : display_(protocol.display()), definition_(protocol.imageObserver()),
      experiment_(protocol.controller()), subjectId_(std::move(subjectId)) {
  if (experiment_ != "rotating-cylinder" && experiment_ != "depth-discrimination") {
    throw InputError(fmt::format("--observer image answers rotating-cylinder and "
                                 "depth-discrimination, not '{}'",
                                 experiment_));
  }
  observerSeed_ = deriveStreamSeed(definition_.seed, fnv1a64(subjectId_));
  const double rateHz = displayFrameRateHz(display_);
  framesPerExposure_ = exposureFrames(protocol.exposure().durationMs, rateHz).frames;
  // Half-way between the first and the last frame shown.
  midExposureS_ = 0.5 * (framesPerExposure_ - 1) / rateHz;
}

std::string ImageObserver::description() const {
  return fmt::format("image observer ({}, seed {}, subject {}; disparity noise {} arcsec, speed "
                     "Weber fraction {}, eyes {} mm apart, head {} mm/s)",
                     protocols::displayKindName(display_.kind()), definition_.seed, subjectId_,
                     definition_.disparityNoiseArcsec, definition_.speedWeberFraction,
                     definition_.eyeSeparationMm, definition_.headSpeedMmPerS);
}

glm::dvec3 ImageObserver::eyeCentreMm(double exposureTimeS) const {
  if (const auto* lightField = display_.lightField()) {
    return {definition_.headSpeedMmPerS * (exposureTimeS - midExposureS_), lightField->viewer.yMm,
            lightField->viewer.zMm};
  }
  return {0.0, 0.0, 0.0}; // monitors: their images do not depend on where the eyes are
}

void ImageObserver::seeFrame(const renderer::PresentedFrame& frame, double exposureTimeS) {
  const int index = framesSeen_++;
  if (experiment_ == "depth-discrimination") {
    // Only the first and the last frame are read: nothing else is simulated or kept.
    if (index == 0) {
      first_ =
          eyeImagesOf(display_, frame, eyeCentreMm(exposureTimeS), definition_.eyeSeparationMm);
    } else if (index == framesPerExposure_ - 1) {
      last_ = eyeImagesOf(display_, frame, eyeCentreMm(exposureTimeS), definition_.eyeSeparationMm);
    }
    return;
  }
  EyeImages eyes =
      eyeImagesOf(display_, frame, eyeCentreMm(exposureTimeS), definition_.eyeSeparationMm);
  if (previous_) {
    const EyeImages& before = *previous_;
    const double dtS = exposureTimeS - previousTimeS_;
    const double arcsecPerPx = before.pixelPitchMm / before.viewingDistanceMm * kArcsecPerRad;
    const int widthPx = powerOfTwoNear(kBlockDeg * std::numbers::pi / 180.0 *
                                       before.viewingDistanceMm / before.pixelPitchMm);
    const int heightPx = widthPx / 2;
    const int maxShiftPx = widthPx * 3 / 8;
    const Bounds lit =
        litBounds({&before.left, &before.right, &eyes.left, &eyes.right}, maxShiftPx);
    // One image in both eyes (the 2D monitor): the right eye's shifts are the left eye's and
    // the disparity is exactly zero, which is what correlating the copies would return.
    const bool sameImage = display_.monitor2d() != nullptr; // eyeImagesOf gives it both eyes
    for (int y0 = lit.y0; y0 + heightPx <= lit.y1; y0 += heightPx) {
      for (int x0 = lit.x0; x0 + widthPx <= lit.x1; x0 += widthPx / 2) {
        const analysis::PixelBlock block{x0, y0, widthPx, heightPx};
        const auto left =
            analysis::horizontalPhaseCorrelation(before.left, eyes.left, block, maxShiftPx);
        const auto right =
            sameImage
                ? left
                : analysis::horizontalPhaseCorrelation(before.right, eyes.right, block, maxShiftPx);
        const auto disparity = sameImage ? analysis::HorizontalShift{0.0, 1.0, left.textured}
                                         : analysis::horizontalPhaseCorrelation(
                                               before.left, before.right, block, maxShiftPx);
        if (!left.textured || !right.textured || !disparity.textured ||
            std::min({left.peak, right.peak, disparity.peak}) < kMinimumPeak) {
          continue;
        }
        const double weight = std::min({left.peak, right.peak, disparity.peak});
        samples_.push_back({0.5 * (left.shiftPx + right.shiftPx) * arcsecPerPx / dtS,
                            disparity.shiftPx * arcsecPerPx, weight});
      }
    }
  }
  previous_ = std::move(eyes);
  previousTimeS_ = exposureTimeS;
}

ImageEvidence ImageObserver::cylinderEvidence(Random& random) {
  WeightedMean nearVelocity, farVelocity, rightSpeed, leftSpeed;
  for (const Sample& s : samples_) {
    const double disparity = s.disparityArcsec + definition_.disparityNoiseArcsec * random.normal();
    // A disparity of exactly zero (no noise, one image for both eyes) is neither near nor far.
    if (disparity < 0.0) {
      nearVelocity.add(s.velocityArcsecPerS, s.weight);
    } else if (disparity > 0.0) {
      farVelocity.add(s.velocityArcsecPerS, s.weight);
    }
    if (s.velocityArcsecPerS > 0.0) {
      rightSpeed.add(s.velocityArcsecPerS, s.weight);
    } else if (s.velocityArcsecPerS < 0.0) {
      leftSpeed.add(-s.velocityArcsecPerS, s.weight);
    }
  }
  ImageEvidence e;
  e.samples = samples_.size();
  e.disparityCue = nearVelocity.value() - farVelocity.value();
  e.speedCue = rightSpeed.value() - leftSpeed.value();
  const double w = definition_.speedWeberFraction;
  e.decision = noisyComparison(nearVelocity, farVelocity, w, random) +
               noisyComparison(rightSpeed, leftSpeed, w, random);
  return e;
}

ImageEvidence ImageObserver::depthEvidence(Random& random) const {
  ImageEvidence e;
  if (!first_) {
    return e;
  }
  const EyeImages& last = last_ ? *last_ : *first_;
  const double arcsecPerPx = first_->pixelPitchMm / first_->viewingDistanceMm * kArcsecPerRad;
  // Centroids [frame][eye][rectangle], pixels.
  std::array<std::array<std::array<double, 2>, 2>, 2> x{};
  for (int f = 0; f < 2; ++f) {
    const EyeImages& eyes = f == 0 ? *first_ : last;
    const auto left = analysis::twoShapeCentroidsX(eyes.left);
    const auto right = analysis::twoShapeCentroidsX(eyes.right);
    if (!left || !right) {
      return e; // the rectangles are not both in view: nothing to compare
    }
    x[f][0] = *left;
    x[f][1] = *right;
  }
  e.samples = 2;
  double relativeDisparityPx = 0.0;
  for (int f = 0; f < 2; ++f) {
    relativeDisparityPx +=
        0.5 * ((x[f][1][0] - x[f][0][0]) - (x[f][1][1] - x[f][0][1])); // left − right rectangle
  }
  e.disparityCue = relativeDisparityPx * arcsecPerPx;
  const double headSign = definition_.headSpeedMmPerS > 0.0   ? 1.0
                          : definition_.headSpeedMmPerS < 0.0 ? -1.0
                                                              : 0.0;
  const bool moved = headSign != 0.0 && last_ && display_.lightField();
  double noisy = e.disparityCue + definition_.disparityNoiseArcsec * random.normal();
  if (moved) {
    double relativeShiftPx = 0.0;
    for (int eye = 0; eye < 2; ++eye) {
      relativeShiftPx += 0.5 * ((x[1][eye][0] - x[0][eye][0]) - (x[1][eye][1] - x[0][eye][1]));
    }
    e.parallaxCue = headSign * relativeShiftPx * arcsecPerPx;
    noisy += e.parallaxCue + definition_.disparityNoiseArcsec * random.normal();
  }
  e.decision = noisy;
  return e;
}

std::optional<Answer> ImageObserver::answer(const ObserverQuestion& question) {
  Random random(deriveTrialSeed(observerSeed_, question.spec.trialIndex));
  evidence_ =
      experiment_ == "depth-discrimination" ? depthEvidence(random) : cylinderEvidence(random);
  if (evidence_.decision == 0.0) {
    evidence_.guessed = true;
    evidence_.decision = random.chance(0.5) ? 1.0 : -1.0;
  }
  previous_.reset();
  first_.reset();
  last_.reset();
  framesSeen_ = 0;
  samples_.clear();
  return Answer(evidence_.decision > 0.0 ? "right" : "left");
}

} // namespace depthcue::experiments
