#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "message_of.hpp"
#include "protocol_xml.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

protocols::Protocol parsed(const test::ProtocolXml& xml) {
  return protocols::parseProtocol(xml.text(), "t.xml", test::bundledDisplays());
}

// The observer of these tests: mu 25, sigma 10, 4 % lapses, median answer time 800 ms.
const test::XmlElement kGauss = test::modelObserver(
    "monitor-2d", "9", test::psychometric("25", "10", "0.04"), test::reactionTime("800", "0.5"));

protocols::Protocol depthProtocol(const test::XmlElement& observer) {
  return parsed(test::ProtocolXml{}
                    .levels("depthMm", {"20", "35"})
                    .design("1", "sequential")
                    .set("exposure", "durationMs", "100")
                    .modelObservers({observer}));
}

// Phi by the complementary error function (a different route than the analysis library's).
double phi(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

PreparedTrial trialAt(double level, const std::string& expected = "left") {
  PreparedTrial t;
  t.stimulusLevel = level;
  t.expected = expected;
  return t;
}

} // namespace

TEST_CASE("the model observer's probability correct is the protocol's psychometric function") {
  const auto protocol = depthProtocol(kGauss);
  const ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S01");
  for (double d : {0.0, 10.0, 25.0, 37.5, 80.0}) {
    INFO("d = " << d);
    const double expected = 0.5 + (1.0 - 0.5 - 0.04) * phi((d - 25.0) / 10.0);
    CHECK(observer.pCorrect(trialAt(d)) == Approx(expected).epsilon(1e-12));
  }
  CHECK(observer.pCorrect(trialAt(25.0)) == Approx(0.73));
}

TEST_CASE("the model observer answers correctly as often as its function says") {
  const auto protocol = depthProtocol(kGauss);
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S07");
  const PreparedTrial trial = trialAt(30.0, "right");
  const protocols::ResponseMapping& responses = protocol.responses();
  const int n = 4000;
  int correct = 0;
  double logRtSum = 0.0;
  for (int i = 0; i < n; ++i) {
    TrialSpec spec;
    spec.trialIndex = static_cast<std::size_t>(i);
    const ObserverQuestion q{spec, trial, responses, protocols::DisplayKind::Monitor2d, 1, 16.7};
    const Answer a = *observer.answer(q);
    REQUIRE((a.response == "left" || a.response == "right"));
    correct += a.response == "right" ? 1 : 0;
    REQUIRE(a.reactionTimeMs.has_value());
    logRtSum += std::log(*a.reactionTimeMs / 800.0);
  }
  const double p = 0.5 + 0.46 * phi(0.5); // 0.82 at d = 30
  const double se = std::sqrt(p * (1 - p) / n);
  CHECK(std::abs(correct / static_cast<double>(n) - p) < 4.0 * se);
  // ln(rt / median) has mean 0 and SD 0.5: the mean of 4000 is within 4 SE = 0.032.
  CHECK(std::abs(logRtSum / n) < 4.0 * 0.5 / std::sqrt(static_cast<double>(n)));
}

TEST_CASE("model answers depend on the subject and the trial only, not on the order asked") {
  const auto protocol = depthProtocol(kGauss);
  ModelObserver a(protocol, protocols::DisplayKind::Monitor2d, "S01");
  ModelObserver b(protocol, protocols::DisplayKind::Monitor2d, "S01");
  ModelObserver other(protocol, protocols::DisplayKind::Monitor2d, "S02");
  const PreparedTrial trial = trialAt(25.0);
  const auto ask = [&](ModelObserver& o, std::size_t index) {
    TrialSpec spec;
    spec.trialIndex = index;
    const ObserverQuestion q{spec, trial, protocol.responses(), protocols::DisplayKind::Monitor2d,
                             1,    16.7};
    return *o.answer(q);
  };
  std::vector<Answer> forward;
  for (std::size_t i = 0; i < 20; ++i) {
    forward.push_back(ask(a, i));
  }
  int differs = 0;
  for (std::size_t k = 20; k-- > 0;) {
    const Answer again = ask(b, k);
    CHECK(again.response == forward[k].response);
    CHECK(*again.reactionTimeMs == *forward[k].reactionTimeMs);
    differs += *ask(other, k).reactionTimeMs != *forward[k].reactionTimeMs ? 1 : 0;
  }
  CHECK(differs == 20);
  CHECK(a.observerSeed() == deriveStreamSeed(9, fnv1a64("S01")));
  CHECK(fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL); // published FNV-1a 64 test vector
}

TEST_CASE("a count answer is off by at least one when wrong and stays in the response range") {
  using test::XmlElement;
  XmlElement definition =
      test::modelObserver("monitor-2d", "3", XmlElement{"accuracy", {{"pCorrect", "0.3"}}},
                          test::reactionTime("100000", "0.2"));
  definition.add(XmlElement{"parameter", {{"name", "countErrorSd"}, {"value", "3"}}});
  const auto protocol = parsed(
      test::ProtocolXml{}
          .experiment("branch-counting", {})
          .drop("conditions")
          .design("1", "sequential")
          .set("exposure", "durationMs", "100")
          .put(XmlElement{"responses",
                          {},
                          {XmlElement{"number", {{"name", "corners"}, {"min", "2"}, {"max", "6"}}}},
                          true})
          .set("seed", "value", "1")
          .modelObservers({definition}));
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S01");
  PreparedTrial trial;
  trial.expectedNumber = 2;
  trial.expected = "2";
  std::set<std::string> seen;
  int exact = 0;
  for (std::size_t i = 0; i < 2000; ++i) {
    TrialSpec spec;
    spec.trialIndex = i;
    const ObserverQuestion q{spec, trial, protocol.responses(), protocols::DisplayKind::Monitor2d,
                             1,    16.7};
    const Answer a = *observer.answer(q);
    const int n = std::stoi(a.response);
    REQUIRE(n >= 2);
    REQUIRE(n <= 6);
    exact += n == 2 ? 1 : 0;
    seen.insert(a.response);
  }
  // Truth at the range's lower end: a wrong answer is always above it, so exactly the
  // correct draws (p = 0.3) give 2.
  CHECK(std::abs(exact / 2000.0 - 0.3) < 4.0 * std::sqrt(0.3 * 0.7 / 2000.0));
  CHECK(seen.size() == 5);
}

TEST_CASE("the model observer reports what it lacks") {
  const auto protocol = depthProtocol(kGauss);
  CHECK_THROWS_WITH(ModelObserver(protocol, protocols::DisplayKind::LightField, "S01"),
                    "t.xml: has no <model-observer display=\"light-field\"> (needed by "
                    "--observer model)");
  const ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S01");
  PreparedTrial noLevel;
  noLevel.expected = "left";
  const std::string message =
      test::messageOf<InputError>([&] { (void)observer.pCorrect(noLevel); });
  CHECK(message.find("a psychometric model observer needs a stimulus level") != std::string::npos);
  test::XmlElement extra = kGauss;
  extra.add(test::XmlElement{"parameter", {{"name", "bias"}, {"value", "1"}}});
  const auto withExtra = depthProtocol(extra);
  const std::string bad = test::messageOf<InputError>(
      [&] { ModelObserver o(withExtra, protocols::DisplayKind::Monitor2d, "S01"); });
  CHECK(bad.find("parameter 'bias': not a model observer parameter (known: countErrorSd)") !=
        std::string::npos);
}

TEST_CASE("focus settings come from the list by trial index, else from the focusSetting factor") {
  PreparedTrial trial;
  protocols::ResponseMapping none;
  TrialSpec spec;
  spec.conditionLevels = {{"focusSetting", "near"}};
  const ObserverQuestion q{spec, trial, none, protocols::DisplayKind::LightField, 1, 80.0};
  TrialSpec second = spec;
  second.trialIndex = 1;
  const ObserverQuestion q1{second, trial, none, protocols::DisplayKind::LightField, 1, 80.0};
  TrialSpec third = spec;
  third.trialIndex = 2;
  const ObserverQuestion q3{third, trial, none, protocols::DisplayKind::LightField, 1, 80.0};
  ListedSettingsObserver listed({"0.5m", "1m"});
  // A resumed session asks from the middle of the plan: trial 1 first still gets entry 1.
  CHECK(listed.answer(q1)->response == "1m");
  CHECK(listed.answer(q)->response == "0.5m");
  CHECK(listed.answer(q1)->response == "1m");
  CHECK_THROWS_WITH(listed.answer(q3), "--focus-settings lists 2 settings; trial 2 has none");
  ListedSettingsObserver fromFactor({});
  CHECK(fromFactor.answer(q)->response == "near");
  TrialSpec bare;
  bare.trialIndex = 4;
  const ObserverQuestion q2{bare, trial, none, protocols::DisplayKind::LightField, 1, 80.0};
  CHECK_THROWS_WITH(fromFactor.answer(q2), "trial 4: no focus setting: the protocol has no "
                                           "focusSetting factor and no --focus-settings were "
                                           "given");
}
