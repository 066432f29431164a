#include "depthcue/experiments/session.hpp"

#include "depthcue/renderer/frame_images.hpp"
#include "depthcue/renderer/gl_context.hpp"

#include <chrono>

namespace depthcue::experiments {

namespace fs = std::filesystem;

HeadlessPresenter::HeadlessPresenter(const protocols::DisplayDescription& display)
    : presenter_(display) {}

void HeadlessPresenter::setTrial(const PreparedTrial& trial) {
  presenter_.setTrial(trial);
  // Geometry scenes do not change during an exposure (display_presenter.hpp): their frames
  // are drawn once and shown again, the same pixels at a fraction of the cost.
  still_ = trial.scene.volumes.empty();
  drawn_ = false;
}

Flip HeadlessPresenter::present(double exposureTimeS) {
  if (!(still_ && drawn_)) {
    last_ = presenter_.render(exposureTimeS);
    drawn_ = true;
  }
  return Flip{exposureTimeS}; // the virtual clock: exactly on time
}

ObserverQuestion exposureQuestion(const RegeneratedTrial& shown,
                                  const protocols::Protocol& protocol, const TrialPlan& plan) {
  return ObserverQuestion{shown.spec,
                          shown.prepared,
                          protocol.responses(),
                          protocol.display().kind(),
                          plan.exposure.frames,
                          plan.exposure.shownMs,
                          protocol.exposure().after};
}

SessionResult runSession(const protocols::Protocol& protocol, const Controller& controller,
                         Observer& observer, const SessionOptions& options) {
  // GL before any file: a machine without GL must not leave an empty session file behind.
  renderer::GlContext context;
  const renderer::GlInfo& gl = context.info();
  HeadlessPresenter presenter(protocol.display());

  SessionEnvironment environment;
  environment.observer = observer.description();
  environment.glVendor = gl.vendor;
  environment.glRenderer = gl.renderer;
  environment.glVersion = gl.version;
  environment.clock = "virtual: frame f of an exposure at f / refresh rate";
  environment.vblankTiming = "not applicable (headless, virtual clock)";
  SessionRunner runner(protocol, controller, options, environment);
  if (options.onStart) {
    options.onStart(runner.resultsFile(), options.resumeFile.has_value(),
                    runner.result().rowsResumed);
  }
  const fs::path imagesDir = options.imagesDir.value_or(
      runner.resultsFile().parent_path() / (runner.resultsFile().stem().string() + "_images"));
  const TrialPlan& plan = runner.plan();

  try {
    while (true) {
      SessionStep step = runner.next();
      if (step.kind == SessionStep::Kind::End) {
        break;
      }
      if (step.kind == SessionStep::Kind::Screen) {
        observer.showScreen(step.screen, step.text);
        continue;
      }
      const RegeneratedTrial& shown = *step.trial;
      // The evidence of an experiment without answers is its images: the first frame's.
      const std::optional<std::string> imagesName = controller.evidenceImagesName(shown.spec);
      // Between the exposure and the presenter: saves the first frame's images where the
      // experiment's evidence is images, and shows each exposure frame to an observer that
      // answers from pixels (not the black frame after it: that one comes after an empty
      // trial's setTrial). The observer's time is taken out of the exposure's render time.
      struct ExposureTap final : Presenter {
        HeadlessPresenter& inner;
        const protocols::DisplayDescription& display;
        const PreparedTrial& exposed;
        Observer& observer;
        std::optional<fs::path> folder;
        bool exposing = false;
        double observerMs = 0.0;
        ExposureTap(HeadlessPresenter& p, const protocols::DisplayDescription& d,
                    const PreparedTrial& e, Observer& o, std::optional<fs::path> f)
            : inner(p), display(d), exposed(e), observer(o), folder(std::move(f)) {}
        void setTrial(const PreparedTrial& trial) override {
          exposing = &trial == &exposed;
          inner.setTrial(trial);
        }
        Flip present(double t) override {
          const Flip flip = inner.present(t);
          if (folder) {
            renderer::writeFrameImages(display, inner.lastFrame(), *folder);
            folder.reset();
          }
          if (exposing && observer.watchesFrames()) {
            const auto start = std::chrono::steady_clock::now();
            observer.seeFrame(inner.lastFrame(), t);
            observerMs +=
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
          }
          return flip;
        }
        bool measuresFlips() const override { return inner.measuresFlips(); }
      } tap(presenter, protocol.display(), shown.prepared, observer,
            imagesName ? std::optional<fs::path>(imagesDir / sanitisedFileName(*imagesName))
                       : std::nullopt);
      Presentation presentation =
          presentExposure(tap, shown.prepared, plan.exposure.frames, plan.exposure.refreshHz,
                          protocol.exposure().after);
      presentation.renderMs -= tap.observerMs;
      const bool black = protocol.exposure().after == protocols::AfterExposure::Black;
      const ObserverQuestion question{shown.spec,
                                      shown.prepared,
                                      protocol.responses(),
                                      protocol.display().kind(),
                                      presentation.framesShown,
                                      presentation.exposureMs,
                                      protocol.exposure().after};
      const std::optional<Answer> answer = observer.answer(question);
      if (!answer) {
        runner.abort();
        return runner.result();
      }
      const RecordedTrial recorded = runner.record(*answer, presentation);
      if (options.onTrial) {
        TrialProgress progress;
        static_cast<RecordedTrial&>(progress) = recorded;
        progress.afterFrame = black ? &presenter.lastFrame() : nullptr;
        options.onTrial(progress);
      }
    }
  } catch (...) {
    // The sidecar is bookkeeping: a failure to write it must not replace the error that
    // stopped the session, which is the one the user needs to see.
    try {
      runner.abort();
    } catch (...) {
    }
    throw;
  }
  return runner.result();
}

} // namespace depthcue::experiments
