// `depthcue validate PROTOCOL.xml [--subject ID]`: checks a protocol, its display file and its
// experiment parameters (through the controller it names), then lists the trials a session
// for that subject would run.

#include "command_list.hpp"
#include "session_support.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <fmt/format.h>
#include <ostream>
#include <string>

namespace depthcue::app {

namespace {

namespace pr = depthcue::protocols;
namespace ex = depthcue::experiments;

std::string designText(const pr::Protocol& p) {
  if (const auto& d = p.design()) {
    std::string blocks = d->blockBy ? fmt::format("blocks by {}", *d->blockBy)
                         : d->order == pr::TrialOrder::LatinSquare
                             ? std::string("each condition a block")
                             : fmt::format("{} block(s)", d->blocks);
    return fmt::format("{} repetition(s) per condition, {}, order {}{}", d->repetitions, blocks,
                       pr::trialOrderName(d->order),
                       d->shuffleWithinBlocks ? ", shuffled within blocks" : "");
  }
  return fmt::format("adaptive, {} track(s), interleave {}", p.adaptive()->tracks.size(),
                     pr::interleaveName(p.adaptive()->interleave));
}

std::string trackText(const pr::AdaptiveTrack& t) {
  if (const auto* s = std::get_if<pr::StaircaseDefinition>(&t.procedure)) {
    return fmt::format("staircase '{}' on {}: {}-up/{}-down from {}, steps {}, {} scale, in [{}, "
                       "{}], stop after {}{} trials, threshold from the last {} reversals",
                       s->id, s->parameter, s->up, s->down, s->start, fmt::join(s->stepSizes, " "),
                       pr::stepScaleName(s->scale), s->min, s->max,
                       s->stopReversals ? fmt::format("{} reversals or ", *s->stopReversals) : "",
                       s->maxTrials, s->thresholdReversals);
  }
  const auto& q = std::get<pr::QuestDefinition>(t.procedure);
  return fmt::format("QUEST '{}' on {}: prior {} (SD {} log10), beta {}, delta {}, gamma {}, "
                     "pThreshold {}, placement {}, in [{}, {}], {} trials",
                     q.id, q.parameter, q.startLevel, q.startSdLog10, q.beta, q.delta, q.gamma,
                     q.pThreshold, pr::questPlacementName(q.placement), q.min, q.max, q.maxTrials);
}

int runValidate(Args& args, Streams& io) {
  const std::optional<std::string> subjectId = args.option("subject");
  const std::string path = args.positional("protocol file");
  args.finish();
  const int subject = subjectId ? ex::subjectNumberFromId(*subjectId) : 1;

  const pr::Protocol protocol = pr::loadProtocol(path);
  // The same lookup `run` does, so an unknown controller names its <experiment> element.
  auto controller = configuredController(protocol);
  const ex::TrialPlan plan = ex::planTrials(protocol, subject);
  ex::checkPlannedTrials(protocol, *controller, plan);

  auto& out = io.out;
  out << fmt::format("protocol: {} ({})\n", protocol.name(), protocol.sourceName());
  out << fmt::format("  sha256: {}\n", protocol.sha256());
  const pr::DisplayDescription& display = protocol.display();
  out << fmt::format("display: {} ({}, {})\n", display.name(), protocol.displayFile().string(),
                     pr::displayKindName(display.kind()));
  out << fmt::format("  sha256: {}\n", protocol.displaySha256());
  const auto& o = protocol.displayOverrides();
  const std::pair<const char*, const std::optional<double>*> overrides[] = {
      {"viewingDistanceMm", &o.viewingDistanceMm},
      {"refreshHz", &o.refreshHz},
      {"eyeSeparationMm", &o.eyeSeparationMm},
      {"viewerYMm", &o.viewerYMm},
      {"viewerZMm", &o.viewerZMm}};
  for (const auto& [name, value] : overrides) {
    if (*value) {
      out << fmt::format("  override {} = {}\n", name, **value);
    }
  }
  out << fmt::format("experiment: {} ({})\n", protocol.controller(),
                     controller->info().displayName);
  for (const ex::ParameterInfo& info : controller->parameters()) {
    const pr::RawParameter* given = protocol.parameter(info.name);
    std::string value =
        given ? given->value
              : (info.defaultValue.empty() ? std::string("(derived or unset)")
                                           : std::string(info.defaultValue) + " (default)");
    out << fmt::format("  {:<22} {:<24} {:<6} {}\n", info.name, value, info.unit, info.rangeText());
  }
  out << fmt::format("conditions: {}\n", plan.conditions.size());
  for (const pr::Factor& f : protocol.factors()) {
    out << fmt::format("  factor {}: {}\n", f.name, fmt::join(f.levels, ", "));
  }
  out << fmt::format("design: {}\n", designText(protocol));
  if (protocol.adaptive()) {
    for (const pr::AdaptiveTrack& t : protocol.adaptive()->tracks) {
      out << fmt::format("  {}\n", trackText(t));
    }
  }
  out << fmt::format("exposure: {} ms = {} frame(s) at {} Hz ({} ms shown), then {}\n",
                     plan.exposure.requestedMs, plan.exposure.frames, plan.exposure.refreshHz,
                     plan.exposure.shownMs, pr::afterExposureName(protocol.exposure().after));
  const pr::ResponseMapping& r = protocol.responses();
  if (r.number) {
    out << fmt::format("responses: number '{}' in [{}, {}]\n", r.number->name, r.number->min,
                       r.number->max);
  } else if (!r.keys.empty()) {
    std::string keys;
    for (const pr::KeyResponse& k : r.keys) {
      keys += fmt::format("{}{} = {}", keys.empty() ? "" : ", ", k.name, k.key);
    }
    out << fmt::format("responses: {}\n", keys);
  } else {
    out << "responses: none\n";
  }
  std::string models;
  for (const pr::ModelObserverDefinition& m : protocol.modelObservers()) {
    models += fmt::format("{}{}", models.empty() ? "" : ", ", pr::displayKindName(m.display));
  }
  out << fmt::format("model observers: {}\n", models.empty() ? "none" : models);
  out << fmt::format(
      "subject: {} (session seed {}{})\n", subject, plan.sessionSeed,
      plan.latinSquareRow ? fmt::format(", latin-square row {}", *plan.latinSquareRow) : "");
  out << fmt::format("trials: {} in {} block(s)\n", plan.trials.size(), plan.blockCount);
  const double expectedS = ex::expectedSessionS(protocol, plan);
  out << fmt::format("expected duration: about {:.1f} min (exposures and model-observer answer "
                     "times; breaks and screens not counted)\n",
                     expectedS / 60.0);
  out << fmt::format("{:>5}  {:>5}  {:<8}  {:>20}  {:>6}  {}\n", "index", "block", "practice",
                     "trial seed", "frames", "condition");
  for (const ex::PlannedTrial& t : plan.trials) {
    std::string what = plan.conditions[t.condition].label();
    if (t.track) {
      what += fmt::format("{}track {}", what.empty() ? "" : ", ",
                          protocol.adaptive()->tracks[*t.track].id());
    }
    if (t.fixedLevel) {
      what += fmt::format("{}level {}", what.empty() ? "" : ", ", *t.fixedLevel);
    }
    if (t.breakBefore) {
      what += what.empty() ? "(break before)" : "  (break before)";
    }
    out << fmt::format("{:>5}  {:>5}  {:<8}  {:>20}  {:>6}  {}\n", t.index, t.block,
                       t.practice ? "yes" : "no", t.seed, plan.exposure.frames, what);
  }
  out << "protocol is valid\n";
  return 0;
}

} // namespace

const Command& validateCommand() {
  static const Command command{
      "validate", "check a protocol and its display file and list the trials it would run",
      "usage: depthcue validate PROTOCOL.xml [--subject ID]\n\n"
      "Checks the protocol (schema rules, display file, experiment parameters through the\n"
      "named controller) and lists the trials a session for subject ID (default 1) would run:\n"
      "index, block, practice, trial seed, frames of exposure and condition. The subject\n"
      "number is ID's trailing digits (S07 is 7). Exit code 2 with one line naming\n"
      "file:line:column when something is wrong.\n",
      runValidate};
  return command;
}

} // namespace depthcue::app
