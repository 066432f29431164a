#pragma once

// Headless sessions answered by a protocol's model observer: the set-up (controller, observer,
// options) that session, command-line and GUI tests would each write again. Header-only, as
// it needs depthcue::experiments, which only the experiments, gui and app tests link.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace depthcue::test {

// Stops the session (answers nullopt) when trial `stopAt` comes; else answers as `inner`.
class StoppingObserver final : public experiments::Observer {
public:
  StoppingObserver(Observer& inner, std::size_t stopAt) : inner_(inner), stopAt_(stopAt) {}
  std::string description() const override { return inner_.description(); }
  void showScreen(experiments::ScreenKind kind, std::string_view text) override {
    inner_.showScreen(kind, text);
  }
  std::optional<experiments::Answer> answer(const experiments::ObserverQuestion& q) override {
    if (q.spec.trialIndex == stopAt_) {
      return std::nullopt;
    }
    return inner_.answer(q);
  }

private:
  Observer& inner_;
  std::size_t stopAt_;
};

// The options of a new session of `subject` written into `outDir`.
inline experiments::SessionOptions newSession(const std::string& subject,
                                              const std::filesystem::path& outDir) {
  experiments::SessionOptions options;
  options.subjectId = subject;
  options.outDir = outDir;
  return options;
}

// The options that resume `resultsFile` as `subject`.
inline experiments::SessionOptions resumedSession(const std::string& subject,
                                                  const std::filesystem::path& resultsFile) {
  experiments::SessionOptions options = newSession(subject, {});
  options.resumeFile = resultsFile;
  return options;
}

// A protocol's configured controller and its model observer for `subject` on the protocol's
// display, for tests whose observer wraps the model (to record or inspect what it is asked).
struct ModelSession {
  ModelSession(const protocols::Protocol& p, const std::string& subject)
      : protocol(p), controller(experiments::configuredController(p)),
        model(p, p.display().kind(), subject) {}

  // The session of `options` asked through `observer`.
  experiments::SessionResult run(const experiments::SessionOptions& options,
                                 experiments::Observer& observer) const {
    return experiments::runSession(protocol, *controller, observer, options);
  }

  const protocols::Protocol& protocol;
  std::unique_ptr<experiments::Controller> controller;
  experiments::ModelObserver model;
};

// Runs the session of `options` (new or resumed) headless, answered by the protocol's model
// observer for options.subjectId; with `stopAt`, the observer stops it when that trial comes.
inline experiments::SessionResult runModelSession(const protocols::Protocol& protocol,
                                                  const experiments::SessionOptions& options,
                                                  std::optional<std::size_t> stopAt = {}) {
  ModelSession session(protocol, options.subjectId);
  if (!stopAt) {
    return session.run(options, session.model);
  }
  StoppingObserver stopping(session.model, *stopAt);
  return session.run(options, stopping);
}

} // namespace depthcue::test
