#include "depthcue/protocols/protocol.hpp"

#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/sha256.hpp"
#include "depthcue/core/text.hpp"
#include "depthcue/protocols/key_names.hpp"
#include "xml_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <set>

namespace depthcue::protocols {

namespace {

constexpr std::array<std::string_view, 1> kRtNames = {"log-normal"};
constexpr std::array<std::string_view, 2> kBoolNames = {"false", "true"};

// Counts (repetitions, trials, reversals) stay far below int overflow.
const IntegerRange kCount = IntegerRange::between(1, 100000);

bool optionalBool(const XmlElement& e, std::string_view attribute, bool schemaDefault) {
  if (!e.has(attribute)) {
    return schemaDefault;
  }
  return e.requiredChoice(attribute, kBoolNames) == 1;
}

RawParameter parseParameter(const XmlElement& e) {
  e.expectAttributes({"name", "value"});
  e.expectChildren({});
  RawParameter p;
  p.name = e.requiredString("name");
  if (!e.has("value")) {
    e.failAttribute("value", "required");
  }
  p.value = *e.optionalString("value");
  p.location = e.location().text();
  return p;
}

std::vector<RawParameter> parseParameters(const XmlElement& parent) {
  std::vector<RawParameter> parameters;
  for (const XmlElement& e : parent.children("parameter")) {
    RawParameter p = parseParameter(e);
    for (const RawParameter& earlier : parameters) {
      if (earlier.name == p.name) {
        e.failAttribute("name", fmt::format("parameter '{}' is given twice (first at {})", p.name,
                                            earlier.location));
      }
    }
    parameters.push_back(std::move(p));
  }
  return parameters;
}

// --- display ----------------------------------------------------------------------------------

DisplayOverrides parseDisplayOverrides(const XmlElement& e) {
  // A braced list runs left to right: the first bad attribute in this order is the one reported.
  return {.viewingDistanceMm = e.optionalNumber("viewingDistanceMm", NumberRange::positive()),
          .refreshHz = e.optionalNumber("refreshHz", NumberRange::positive()),
          .eyeSeparationMm = e.optionalNumber("eyeSeparationMm", NumberRange::positive()),
          .viewerYMm = e.optionalNumber("viewerYMm", NumberRange::any()),
          .viewerZMm = e.optionalNumber("viewerZMm", NumberRange::positive())};
}

void rejectOverride(const XmlElement& e, std::string_view attribute, std::string_view kinds,
                    const DisplayDescription& display) {
  if (e.has(attribute)) {
    e.failAttribute(attribute, fmt::format("applies to {} displays only; '{}' is {}", kinds,
                                           display.sourceName(), displayKindName(display.kind())));
  }
}

DisplayDescription applyOverrides(const XmlElement& e, const DisplayOverrides& o,
                                  const DisplayDescription& display) {
  DisplayDescription::Model model = display.model();
  if (auto* lf = std::get_if<LightFieldDisplay>(&model)) {
    rejectOverride(e, "viewingDistanceMm", "monitor-2d and stereo-monitor", display);
    rejectOverride(e, "eyeSeparationMm", "stereo-monitor", display);
    lf->framelets.refreshHz = o.refreshHz.value_or(lf->framelets.refreshHz);
    lf->viewer.yMm = o.viewerYMm.value_or(lf->viewer.yMm);
    lf->viewer.zMm = o.viewerZMm.value_or(lf->viewer.zMm);
  } else {
    rejectOverride(e, "viewerYMm", "light-field", display);
    rejectOverride(e, "viewerZMm", "light-field", display);
    MonitorDisplay* monitor = std::get_if<MonitorDisplay>(&model);
    if (auto* stereo = std::get_if<StereoMonitorDisplay>(&model)) {
      monitor = &stereo->monitor;
      stereo->eyeSeparationMm = o.eyeSeparationMm.value_or(stereo->eyeSeparationMm);
    } else {
      rejectOverride(e, "eyeSeparationMm", "stereo-monitor", display);
    }
    monitor->viewingDistanceMm = o.viewingDistanceMm.value_or(monitor->viewingDistanceMm);
    monitor->refreshHz = o.refreshHz.value_or(monitor->refreshHz);
  }
  return DisplayDescription(display.name(), display.sourceName(), std::move(model));
}

// --- conditions -------------------------------------------------------------------------------

std::size_t conditionCount(const std::vector<Factor>& factors) {
  std::size_t n = 1;
  for (const Factor& f : factors) {
    n *= f.levels.size();
  }
  return n;
}

std::vector<Factor> parseConditions(const XmlElement& e) {
  e.expectAttributes({});
  e.expectChildren({"factor"});
  std::vector<Factor> factors;
  const auto elements = e.children("factor");
  if (elements.empty()) {
    e.fail("needs at least one <factor>");
  }
  for (const XmlElement& f : elements) {
    f.expectAttributes({"name"});
    f.expectChildren({"level"});
    Factor factor;
    factor.name = f.requiredString("name");
    factor.location = f.location().text();
    for (const Factor& earlier : factors) {
      if (earlier.name == factor.name) {
        f.failAttribute("name", fmt::format("factor '{}' is defined twice (first at {})",
                                            factor.name, earlier.location));
      }
    }
    for (const XmlElement& l : f.children("level")) {
      l.expectAttributes({"value"});
      l.expectChildren({});
      std::string value = l.requiredString("value");
      if (std::find(factor.levels.begin(), factor.levels.end(), value) != factor.levels.end()) {
        l.failAttribute("value",
                        fmt::format("level '{}' appears twice in factor '{}'", value, factor.name));
      }
      factor.levels.push_back(std::move(value));
    }
    if (factor.levels.empty()) {
      f.fail(fmt::format("factor '{}' needs at least one <level>", factor.name));
    }
    // Checked before multiplying: both factors of the product stay small enough for 64 bits
    // (conditions so far <= kMaxConditions, levels <= the file's size).
    const std::size_t before = conditionCount(factors);
    if (factor.levels.size() > kMaxConditions / before) {
      f.fail(fmt::format("with factor '{}' ({} levels) the protocol has {} conditions, more than "
                         "the {} a protocol may have",
                         factor.name, factor.levels.size(), before * factor.levels.size(),
                         kMaxConditions));
    }
    factors.push_back(std::move(factor));
  }
  return factors;
}

// "factor=level, factor=level" naming every factor once → condition index (last factor fastest).
std::size_t parseConditionSelector(const XmlElement& e, const std::vector<Factor>& factors) {
  if (!e.has("condition")) {
    if (!factors.empty()) {
      e.failAttribute("condition", "required when the protocol has factors (give "
                                   "'factor=level' for each factor, separated by ',')");
    }
    return 0;
  }
  const std::string text = e.requiredString("condition");
  if (factors.empty()) {
    e.failAttribute("condition", "the protocol has no factors");
  }
  std::vector<std::optional<std::size_t>> chosen(factors.size());
  for (const std::string_view piece : splitAt(text, ',')) {
    const std::string_view item = trimmed(piece);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      e.failAttribute("condition", fmt::format("'{}' is not factor=level", item));
    }
    const std::string_view factorName = trimmed(item.substr(0, eq));
    const std::string_view levelName = trimmed(item.substr(eq + 1));
    const auto f = std::find_if(factors.begin(), factors.end(),
                                [&](const Factor& x) { return x.name == factorName; });
    if (f == factors.end()) {
      e.failAttribute("condition", fmt::format("unknown factor '{}'", factorName));
    }
    const auto fi = static_cast<std::size_t>(f - factors.begin());
    if (chosen[fi]) {
      e.failAttribute("condition", fmt::format("factor '{}' is given twice", factorName));
    }
    const auto l = std::find(f->levels.begin(), f->levels.end(), levelName);
    if (l == f->levels.end()) {
      e.failAttribute("condition",
                      fmt::format("factor '{}' has no level '{}'", factorName, levelName));
    }
    chosen[fi] = static_cast<std::size_t>(l - f->levels.begin());
  }
  std::size_t index = 0;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    if (!chosen[i]) {
      e.failAttribute("condition", fmt::format("factor '{}' is missing", factors[i].name));
    }
    index = index * factors[i].levels.size() + *chosen[i];
  }
  return index;
}

// --- design -----------------------------------------------------------------------------------

// The session's trial count within kMaxSessionTrials, refused at the element that passes it:
// the design's repetitions, the adaptive track that adds the most, or the practice.
void checkSessionTrials(const Protocol::Data& d, const XmlElement* design,
                        const XmlElement* adaptive, const std::optional<XmlElement>& practice) {
  // Every count here is at most kMaxConditions x 100 000 or a sum of a few such: no overflow.
  std::size_t trials = 0;
  if (d.design && design != nullptr) {
    const std::size_t conditions = conditionCount(d.factors);
    trials = conditions * static_cast<std::size_t>(d.design->repetitions);
    if (trials > kMaxSessionTrials) {
      design->failAttribute(
          "repetitions", fmt::format("{} conditions x {} repetitions are {} trials, more than "
                                     "the {} a session may have",
                                     conditions, d.design->repetitions, trials, kMaxSessionTrials));
    }
  }
  if (d.adaptive && adaptive != nullptr) {
    for (const AdaptiveTrack& track : d.adaptive->tracks) {
      trials += static_cast<std::size_t>(track.maxTrials());
      if (trials > kMaxSessionTrials) {
        adaptive->fail(fmt::format("with track '{}' the tracks' maxTrials add up to {} trials, "
                                   "more than the {} a session may have",
                                   track.id(), trials, kMaxSessionTrials));
      }
    }
  }
  if (d.practice && practice) {
    const std::size_t all = trials + static_cast<std::size_t>(d.practice->trials);
    if (all > kMaxSessionTrials) {
      practice->failAttribute("trials",
                              fmt::format("{} practice trials make the session {} trials, more "
                                          "than the {} a session may have",
                                          d.practice->trials, all, kMaxSessionTrials));
    }
  }
}

Design parseDesign(const XmlElement& e, const std::vector<Factor>& factors) {
  e.expectAttributes({"repetitions", "order", "blocks", "blockBy", "shuffleWithinBlocks"});
  e.expectChildren({});
  Design d;
  d.repetitions = static_cast<int>(e.requiredInteger("repetitions", kCount));
  d.order = e.requiredChoice("order", trialOrderName);
  // Schema default: one block.
  d.blocks = static_cast<int>(e.optionalInteger("blocks", kCount).value_or(1));
  if (e.has("blockBy")) {
    const std::string by = e.requiredString("blockBy");
    if (std::none_of(factors.begin(), factors.end(),
                     [&](const Factor& f) { return f.name == by; })) {
      e.failAttribute("blockBy", fmt::format("'{}' is not a factor of <conditions>", by));
    }
    if (e.has("blocks")) {
      e.failAttribute("blocks", "give either blocks or blockBy, not both");
    }
    if (d.order == TrialOrder::Shuffled) {
      e.failAttribute("blockBy", "order 'shuffled' mixes all trials, so blocks by a factor need "
                                 "order 'sequential', 'shuffled-within-blocks' or 'latin-square'");
    }
    d.blockBy = by;
  }
  if (d.repetitions % d.blocks != 0) {
    e.failAttribute("blocks",
                    fmt::format("{} blocks do not divide {} repetitions", d.blocks, d.repetitions));
  }
  if (d.order == TrialOrder::LatinSquare && !d.blockBy && d.blocks != 1) {
    e.failAttribute("blocks", "latin-square without blockBy makes every condition a block; "
                              "blocks must be 1");
  }
  if (e.has("shuffleWithinBlocks") && d.order != TrialOrder::LatinSquare) {
    e.failAttribute("shuffleWithinBlocks", "applies to order 'latin-square' only");
  }
  // Schema default: false.
  d.shuffleWithinBlocks = optionalBool(e, "shuffleWithinBlocks", false);
  return d;
}

StaircaseDefinition parseStaircase(const XmlElement& e, const std::vector<Factor>& factors,
                                   std::size_t& condition) {
  e.expectAttributes({"id", "parameter", "start", "up", "down", "stepSizes", "scale", "min", "max",
                      "stopReversals", "maxTrials", "thresholdReversals", "condition"});
  e.expectChildren({});
  StaircaseDefinition s;
  s.location = e.location().text();
  s.id = e.requiredString("id");
  s.parameter = e.requiredString("parameter");
  s.up = static_cast<int>(e.requiredInteger("up", IntegerRange::between(1, 100)));
  s.down = static_cast<int>(e.requiredInteger("down", IntegerRange::between(1, 100)));
  // Schema default: linear.
  s.scale = e.has("scale") ? e.requiredChoice("scale", stepScaleName) : StepScale::Linear;
  s.min = e.requiredNumber("min", s.scale == StepScale::Log10 ? NumberRange::positive()
                                                              : NumberRange::any());
  s.max = e.requiredNumber("max", NumberRange::any());
  if (!(s.max > s.min)) {
    e.failAttribute("max", fmt::format("{} is not greater than min {}", s.max, s.min));
  }
  s.start = e.requiredNumber("start", NumberRange::closedInterval(s.min, s.max));
  const std::string steps = e.requiredString("stepSizes");
  for (const std::string_view part : splitWords(steps)) {
    const auto value = parseDouble(part);
    if (!value || !(*value > 0.0)) {
      e.failAttribute("stepSizes", fmt::format("'{}' is not a number > 0", part));
    }
    s.stepSizes.push_back(*value);
  }
  if (s.stepSizes.empty()) {
    e.failAttribute("stepSizes", "needs at least one step size");
  }
  s.stopReversals = e.optionalInteger("stopReversals", kCount);
  s.maxTrials = static_cast<int>(e.requiredInteger("maxTrials", kCount));
  // Default: the last 6 reversals (fewer when the staircase stops sooner), the usual count
  // after the first reversals, which still carry the start's bias, are left out.
  s.thresholdReversals = static_cast<int>(
      e.optionalInteger("thresholdReversals", kCount)
          .value_or(std::min<long long>(kDefaultThresholdReversals,
                                        s.stopReversals.value_or(kDefaultThresholdReversals))));
  if (s.stopReversals && s.thresholdReversals > *s.stopReversals) {
    e.failAttribute("thresholdReversals", fmt::format("{} is more than stopReversals {}",
                                                      s.thresholdReversals, *s.stopReversals));
  }
  condition = parseConditionSelector(e, factors);
  return s;
}

QuestDefinition parseQuest(const XmlElement& e, const std::vector<Factor>& factors,
                           std::size_t& condition) {
  e.expectAttributes({"id", "parameter", "startLevel", "startSdLog10", "beta", "delta", "gamma",
                      "pThreshold", "grainLog10", "rangeLog10", "placement", "quantile", "min",
                      "max", "maxTrials", "condition"});
  e.expectChildren({});
  QuestDefinition q;
  q.location = e.location().text();
  q.id = e.requiredString("id");
  q.parameter = e.requiredString("parameter");
  q.min = e.requiredNumber("min", NumberRange::positive());
  q.max = e.requiredNumber("max", NumberRange::positive());
  if (!(q.max > q.min)) {
    e.failAttribute("max", fmt::format("{} is not greater than min {}", q.max, q.min));
  }
  q.startLevel = e.requiredNumber("startLevel", NumberRange::positive());
  q.startSdLog10 = e.requiredNumber("startSdLog10", NumberRange::positive());
  // Schema defaults (Watson & Pelli 1983's usual values): beta 3.5, delta 0.01, pThreshold
  // 0.82, grain 0.01 log units, range 5 log units, placement mean.
  q.beta = e.optionalNumber("beta", NumberRange::positive()).value_or(3.5);
  q.delta = e.optionalNumber("delta", NumberRange{0.0, 1.0, false, true}).value_or(0.01);
  q.gamma = e.requiredNumber("gamma", NumberRange{0.0, 1.0, false, true});
  q.pThreshold = e.optionalNumber("pThreshold", NumberRange::openInterval(0.0, 1.0)).value_or(0.82);
  const double lowest = q.gamma;
  const double highest = 1.0 - q.delta + q.delta * q.gamma;
  if (!(q.pThreshold > lowest && q.pThreshold < highest)) {
    e.failAttribute("pThreshold",
                    fmt::format("{} must lie between the guess rate gamma {} and 1 - delta·(1 - "
                                "gamma) = {}",
                                q.pThreshold, lowest, highest));
  }
  q.grainLog10 = e.optionalNumber("grainLog10", NumberRange::positive()).value_or(0.01);
  q.rangeLog10 = e.optionalNumber("rangeLog10", NumberRange::positive()).value_or(5.0);
  if (q.rangeLog10 / q.grainLog10 > 100000.0) {
    e.failAttribute("grainLog10", fmt::format("{} gives more than 100000 grid points over "
                                              "rangeLog10 {}",
                                              q.grainLog10, q.rangeLog10));
  }
  q.placement =
      e.has("placement") ? e.requiredChoice("placement", questPlacementName) : QuestPlacement::Mean;
  if (q.placement == QuestPlacement::Quantile) {
    q.quantile = e.requiredNumber("quantile", NumberRange::openInterval(0.0, 1.0));
  } else if (e.has("quantile")) {
    e.failAttribute("quantile", "applies to placement 'quantile' only");
  }
  q.maxTrials = static_cast<int>(e.requiredInteger("maxTrials", kCount));
  condition = parseConditionSelector(e, factors);
  return q;
}

AdaptiveDesign parseAdaptive(const XmlElement& e, const std::vector<Factor>& factors) {
  e.expectAttributes({"interleave"});
  e.expectChildren({"staircase", "quest"});
  AdaptiveDesign a;
  a.interleave = e.requiredChoice("interleave", interleaveName);
  // Tracks keep document order over both element kinds: collect both and sort by their
  // position in the text (line, column).
  auto staircases = e.children("staircase");
  auto quests = e.children("quest");
  std::vector<XmlElement> all;
  all.insert(all.end(), staircases.begin(), staircases.end());
  all.insert(all.end(), quests.begin(), quests.end());
  if (all.empty()) {
    e.fail("needs at least one <staircase> or <quest>");
  }
  auto lineColumn = [](const XmlElement& x) {
    const SourceLocation where = x.location();
    return std::pair(where.line, where.column);
  };
  std::stable_sort(all.begin(), all.end(), [&](const XmlElement& x, const XmlElement& y) {
    return lineColumn(x) < lineColumn(y);
  });
  for (const XmlElement& t : all) {
    AdaptiveTrack track;
    if (t.name() == "staircase") {
      track.procedure = parseStaircase(t, factors, track.condition);
    } else {
      track.procedure = parseQuest(t, factors, track.condition);
    }
    for (const AdaptiveTrack& earlier : a.tracks) {
      if (earlier.id() == track.id()) {
        t.failAttribute("id", fmt::format("track id '{}' is used twice", track.id()));
      }
    }
    a.tracks.push_back(std::move(track));
  }
  return a;
}

// --- the rest ---------------------------------------------------------------------------------

std::optional<std::string> screenText(const XmlElement& screens, std::string_view name) {
  const auto e = screens.optionalChild(name);
  if (!e) {
    return std::nullopt;
  }
  e->expectAttributes({"text"});
  e->expectChildren({});
  return e->requiredString("text");
}

BreakRule parseBreak(const XmlElement& e) {
  e.expectAttributes({"everyTrials", "betweenBlocks", "text"});
  e.expectChildren({});
  BreakRule b;
  const auto every = e.optionalInteger("everyTrials", kCount);
  if (every) {
    b.everyTrials = static_cast<int>(*every);
  }
  // Schema default: false.
  b.betweenBlocks = optionalBool(e, "betweenBlocks", false);
  if (!b.everyTrials && !b.betweenBlocks) {
    e.fail("asks for no breaks: give everyTrials and/or betweenBlocks=\"true\"");
  }
  b.text = e.requiredString("text");
  return b;
}

// A key name attribute in Qt's canonical spelling; Escape is the pause key.
std::string keyNameOf(const XmlElement& e, std::string_view attribute) {
  const std::string given = e.requiredString(attribute);
  if (const auto canonical = canonicalKeyName(given)) {
    return *canonical;
  }
  if (given == "Escape" || given == "Esc") {
    e.failAttribute(attribute, "Escape pauses the session and cannot be a response");
  }
  e.failAttribute(attribute,
                  fmt::format("'{}' is not a key name (known: {})", given, keyNamesSummary()));
}

ResponseMapping parseResponses(const XmlElement& e) {
  e.expectAttributes({});
  e.expectChildren({"key", "number"});
  ResponseMapping r;
  for (const XmlElement& k : e.children("key")) {
    k.expectAttributes({"response", "key"});
    k.expectChildren({});
    KeyResponse kr{k.requiredString("response"), keyNameOf(k, "key")};
    for (const KeyResponse& earlier : r.keys) {
      if (earlier.name == kr.name) {
        k.failAttribute("response", fmt::format("response '{}' is mapped twice", kr.name));
      }
      if (earlier.key == kr.key) {
        k.failAttribute("key", fmt::format("key '{}' is used for both '{}' and '{}'", kr.key,
                                           earlier.name, kr.name));
      }
    }
    r.keys.push_back(std::move(kr));
  }
  if (const auto n = e.optionalChild("number")) {
    n->expectAttributes({"name", "min", "max"});
    n->expectChildren({});
    if (!r.keys.empty()) {
      n->fail("a protocol takes key responses or one number response, not both");
    }
    NumberResponse nr;
    nr.name = n->requiredString("name");
    nr.min = n->requiredInteger("min", IntegerRange{});
    nr.max = n->requiredInteger("max", IntegerRange{});
    if (nr.max < nr.min) {
      n->failAttribute("max", fmt::format("{} is less than min {}", nr.max, nr.min));
    }
    r.number = nr;
  }
  if (r.empty()) {
    e.fail("needs at least one <key> or a <number>");
  }
  return r;
}

std::uint64_t parseSeedValue(const XmlElement& e, std::string_view attribute) {
  const std::string text = e.requiredString(attribute);
  // parseUnsigned, not parseInteger: a seed takes the whole uint64 range, beyond long long.
  const auto value = parseUnsigned(text);
  if (!value) {
    e.failAttribute(attribute,
                    fmt::format("'{}' is not a whole number in [0, 18446744073709551615]", text));
  }
  return *value;
}

ModelObserverDefinition parseModelObserver(const XmlElement& e) {
  e.expectAttributes({"display", "seed"});
  e.expectChildren({"psychometric", "accuracy", "reaction-time", "parameter"});
  ModelObserverDefinition m;
  m.location = e.location().text();
  m.display = e.requiredChoice("display", displayKindName);
  m.seed = parseSeedValue(e, "seed");
  const auto psychometric = e.optionalChild("psychometric");
  const auto accuracy = e.optionalChild("accuracy");
  if (psychometric && accuracy) {
    accuracy->fail("give either <psychometric> or <accuracy>, not both");
  }
  if (psychometric) {
    const XmlElement& p = *psychometric;
    p.expectAttributes({"shape", "mu", "sigma", "guess", "lapse"});
    p.expectChildren({});
    ModelPsychometric mp;
    mp.shape = p.requiredChoice("shape", modelShapeName);
    mp.mu = p.requiredNumber("mu", mp.shape == ModelShape::Weibull ? NumberRange::positive()
                                                                   : NumberRange::any());
    mp.sigma = p.requiredNumber("sigma", NumberRange::positive());
    mp.guess = p.requiredNumber("guess", NumberRange{0.0, 1.0, false, true});
    mp.lapse = p.requiredNumber("lapse", NumberRange{0.0, 1.0, false, true});
    if (!(mp.guess + mp.lapse < 1.0)) {
      p.failAttribute("lapse", fmt::format("guess {} + lapse {} must be < 1", mp.guess, mp.lapse));
    }
    m.answer = mp;
  } else if (accuracy) {
    accuracy->expectAttributes({"pCorrect"});
    accuracy->expectChildren({});
    m.answer =
        ModelAccuracy{accuracy->requiredNumber("pCorrect", NumberRange::closedInterval(0, 1))};
  } else {
    e.fail("needs <psychometric> or <accuracy>");
  }
  const XmlElement rt = e.requiredChild("reaction-time");
  rt.expectAttributes({"distribution", "medianMs", "spread"});
  rt.expectChildren({});
  m.reactionTime.distribution =
      static_cast<ReactionTimeDistribution>(rt.requiredChoice("distribution", kRtNames));
  m.reactionTime.medianMs = rt.requiredNumber("medianMs", NumberRange::positive());
  m.reactionTime.spread = rt.requiredNumber("spread", NumberRange::atLeast(0.0));
  m.parameters = parseParameters(e);
  return m;
}

ImageObserverDefinition parseImageObserver(const XmlElement& e) {
  e.expectAttributes(
      {"seed", "disparityNoiseArcsec", "speedWeberFraction", "eyeSeparationMm", "headSpeedMmPerS"});
  e.expectChildren({});
  ImageObserverDefinition m;
  m.location = e.location().text();
  m.seed = parseSeedValue(e, "seed");
  m.disparityNoiseArcsec =
      e.optionalNumber("disparityNoiseArcsec", NumberRange::atLeast(0.0)).value_or(30.0);
  m.speedWeberFraction =
      e.optionalNumber("speedWeberFraction", NumberRange::atLeast(0.0)).value_or(0.07);
  m.eyeSeparationMm = e.optionalNumber("eyeSeparationMm", NumberRange::positive()).value_or(65.0);
  m.headSpeedMmPerS = e.optionalNumber("headSpeedMmPerS", NumberRange::any()).value_or(0.0);
  return m;
}

// The exposure must round to at least one frame at the display's frame rate; checked when
// the protocol is read and again for `--display FILE` (Protocol::withDisplay).
void checkExposureOnDisplay(double durationMs, const DisplayDescription& display,
                            const SourceLocation& where) {
  const double rateHz = exposureFrameRateHz(display);
  if (std::round(durationMs * rateHz / 1000.0) < 1.0) {
    throw XmlError(fmt::format("{} ms is less than half a frame at {} Hz ({:.2f} ms per frame)",
                               durationMs, rateHz, 1000.0 / rateHz),
                   where);
  }
}

} // namespace

// --- RawParameter -----------------------------------------------------------------------------

void RawParameter::fail(std::string_view message) const {
  throw XmlError(fmt::format("{}: parameter '{}': {}", location, name, message));
}

double RawParameter::number(const NumberRange& range) const {
  return checkedValue(value, range, parseDouble, "a number",
                      [this](const std::string& message) { fail(message); });
}

long long RawParameter::integer(const IntegerRange& range) const {
  return checkedValue(value, range, parseInteger, "a whole number",
                      [this](const std::string& message) { fail(message); });
}

std::vector<double> RawParameter::numbers(const NumberRange& range,
                                          std::optional<std::size_t> count) const {
  std::vector<double> values;
  for (const std::string_view part : splitWords(value)) {
    values.push_back(checkedValue(part, range, parseDouble, "a number",
                                  [this](const std::string& message) { fail(message); }));
  }
  if (count && values.size() != *count) {
    fail(fmt::format("needs {} numbers separated by spaces, got {}", *count, values.size()));
  }
  if (values.empty()) {
    fail("needs at least one number");
  }
  return values;
}

bool RawParameter::flag() const {
  if (value == "true") {
    return true;
  }
  if (value == "false") {
    return false;
  }
  fail(fmt::format("'{}' is not one of: true, false", value));
}

std::size_t RawParameter::choice(std::initializer_list<std::string_view> choices) const {
  const auto found = std::find(choices.begin(), choices.end(), value);
  if (found == choices.end()) {
    fail(
        fmt::format("'{}' is not one of: {}", value, joinNames({choices.begin(), choices.size()})));
  }
  return static_cast<std::size_t>(found - choices.begin());
}

double exposureFrameRateHz(const DisplayDescription& display) {
  if (const LightFieldDisplay* lf = display.lightField()) {
    return lf->framelets.refreshHz / static_cast<double>(lf->refreshesPerFrame());
  }
  if (const MonitorDisplay* m = display.monitor2d()) {
    return m->refreshHz;
  }
  return display.stereoMonitor()->monitor.refreshHz;
}

const KeyResponse* ResponseMapping::key(std::string_view name) const {
  for (const KeyResponse& k : keys) {
    if (k.name == name) {
      return &k;
    }
  }
  return nullptr;
}

const std::string& AdaptiveTrack::id() const {
  return std::visit([](const auto& p) -> const std::string& { return p.id; }, procedure);
}
const std::string& AdaptiveTrack::parameter() const {
  return std::visit([](const auto& p) -> const std::string& { return p.parameter; }, procedure);
}
int AdaptiveTrack::maxTrials() const {
  return std::visit([](const auto& p) { return p.maxTrials; }, procedure);
}

// --- Protocol ---------------------------------------------------------------------------------

const RawParameter* Protocol::parameter(std::string_view name) const {
  for (const RawParameter& p : data_.parameters) {
    if (p.name == name) {
      return &p;
    }
  }
  return nullptr;
}

std::vector<std::vector<std::string>> Protocol::conditions() const {
  std::vector<std::vector<std::string>> all;
  const std::size_t n = conditionCount(data_.factors);
  all.reserve(n);
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<std::string> levels(data_.factors.size());
    std::size_t rest = c;
    for (std::size_t f = data_.factors.size(); f-- > 0;) {
      const std::size_t count = data_.factors[f].levels.size();
      levels[f] = data_.factors[f].levels[rest % count];
      rest /= count;
    }
    all.push_back(std::move(levels));
  }
  return all;
}

ImageObserverDefinition Protocol::imageObserver() const {
  if (data_.imageObserver) {
    return *data_.imageObserver;
  }
  ImageObserverDefinition defaults;
  defaults.seed = data_.seed;
  return defaults;
}

const ModelObserverDefinition* Protocol::modelObserver(DisplayKind kind) const {
  for (const ModelObserverDefinition& m : data_.modelObservers) {
    if (m.display == kind) {
      return &m;
    }
  }
  return nullptr;
}

Protocol Protocol::withDisplay(DisplayDescription display, std::string displaySha256) const {
  checkExposureOnDisplay(data_.exposure.durationMs, display, data_.exposureDurationLocation);
  Data copy = data_;
  copy.displayFile = display.sourceName();
  copy.displaySha256 = std::move(displaySha256);
  copy.displayOverrides = {};
  copy.display = std::move(display);
  return Protocol(std::move(copy));
}

Protocol parseProtocol(std::string xml, std::string sourceName,
                       const std::filesystem::path& baseDirectory) {
  const XmlDocument document = XmlDocument::parse(std::move(xml), std::move(sourceName));
  const XmlElement root = document.versionedRoot("depthcue-protocol", kProtocolFormatVersion);
  root.expectAttributes({"version", "name"});
  root.expectChildren({"experiment", "display", "conditions", "design", "adaptive", "practice",
                       "screens", "exposure", "responses", "seed", "model-observer",
                       "image-observer"});
  Protocol::Data d;
  d.name = root.requiredString("name");
  d.sourceName = document.sourceName();
  d.sha256 = sha256Hex(document.text());

  const XmlElement experiment = root.requiredChild("experiment");
  experiment.expectAttributes({"controller"});
  experiment.expectChildren({"parameter"});
  d.controller = experiment.requiredString("controller");
  d.experimentLocation = experiment.location();
  d.parameters = parseParameters(experiment);

  const XmlElement display = root.requiredChild("display");
  display.expectAttributes(
      {"file", "viewingDistanceMm", "refreshHz", "eyeSeparationMm", "viewerYMm", "viewerZMm"});
  display.expectChildren({});
  const std::filesystem::path file = display.requiredString("file");
  d.displayFile = (file.is_absolute() ? file : baseDirectory / file).lexically_normal();
  d.displayOverrides = parseDisplayOverrides(display);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(d.displayFile, ec)) {
    display.failAttribute("file",
                          fmt::format("display file '{}' does not exist", d.displayFile.string()));
  }
  const DisplayDescription named = loadDisplay(d.displayFile);
  d.displaySha256 = sha256FileHex(d.displayFile);
  d.display = applyOverrides(display, d.displayOverrides, named);

  if (const auto conditions = root.optionalChild("conditions")) {
    d.factors = parseConditions(*conditions);
  }

  const auto design = root.optionalChild("design");
  const auto adaptive = root.optionalChild("adaptive");
  if (design && adaptive) {
    adaptive->fail("a protocol has either <design> or <adaptive>, not both");
  }
  if (design) {
    d.design = parseDesign(*design, d.factors);
  } else if (adaptive) {
    d.adaptive = parseAdaptive(*adaptive, d.factors);
  } else {
    root.fail("needs <design> (fixed trials) or <adaptive> (staircases, QUEST)");
  }

  if (const auto practice = root.optionalChild("practice")) {
    practice->expectAttributes({"trials", "level"});
    practice->expectChildren({});
    Practice p;
    p.trials = static_cast<int>(practice->requiredInteger("trials", kCount));
    p.level = practice->optionalNumber("level", NumberRange::any());
    if (d.adaptive && !p.level) {
      practice->failAttribute("level", "required with <adaptive> (the level practice trials show)");
    }
    if (d.design && p.level) {
      practice->failAttribute("level",
                              "applies to <adaptive> protocols only (practice of a <design> "
                              "uses its conditions)");
    }
    if (d.adaptive && p.level) {
      // One level stands for every practice trial, whichever track it cycles through: it
      // means something only when all tracks drive the same stimulus parameter.
      const auto& tracks = d.adaptive->tracks;
      for (const AdaptiveTrack& track : tracks) {
        if (track.parameter() != tracks.front().parameter()) {
          practice->failAttribute(
              "level", fmt::format("one level for tracks that drive different parameters "
                                   "('{}': '{}', '{}': '{}')",
                                   tracks.front().id(), tracks.front().parameter(), track.id(),
                                   track.parameter()));
        }
      }
    }
    d.practice = p;
  }
  checkSessionTrials(d, design ? &*design : nullptr, adaptive ? &*adaptive : nullptr,
                     root.optionalChild("practice"));

  if (const auto screens = root.optionalChild("screens")) {
    screens->expectAttributes({"continueKey"});
    if (screens->optionalString("continueKey")) {
      d.screens.continueKey = keyNameOf(*screens, "continueKey");
    }
    screens->expectChildren({"instructions", "after-practice", "break", "end"});
    d.screens.instructions = screenText(*screens, "instructions");
    d.screens.afterPractice = screenText(*screens, "after-practice");
    d.screens.end = screenText(*screens, "end");
    if (const auto b = screens->optionalChild("break")) {
      d.breaks = parseBreak(*b);
    }
    if (d.screens.afterPractice && !d.practice) {
      screens->requiredChild("after-practice").fail("the protocol has no <practice>");
    }
  }

  const XmlElement exposure = root.requiredChild("exposure");
  exposure.expectAttributes({"durationMs", "after"});
  exposure.expectChildren({});
  d.exposure.durationMs = exposure.requiredNumber("durationMs", NumberRange::positive());
  d.exposure.after = exposure.requiredChoice("after", afterExposureName);
  // Kept for the check on another display.
  d.exposureDurationLocation = exposure.attributeLocation("durationMs");
  checkExposureOnDisplay(d.exposure.durationMs, *d.display, d.exposureDurationLocation);

  if (const auto responses = root.optionalChild("responses")) {
    d.responses = parseResponses(*responses);
  }

  const XmlElement seed = root.requiredChild("seed");
  seed.expectAttributes({"value"});
  seed.expectChildren({});
  d.seed = parseSeedValue(seed, "value");

  for (const XmlElement& m : root.children("model-observer")) {
    ModelObserverDefinition model = parseModelObserver(m);
    for (const ModelObserverDefinition& earlier : d.modelObservers) {
      if (earlier.display == model.display) {
        m.failAttribute("display", fmt::format("a model observer for {} is already defined at {}",
                                               displayKindName(model.display), earlier.location));
      }
    }
    d.modelObservers.push_back(std::move(model));
  }
  if (const auto image = root.optionalChild("image-observer")) {
    d.imageObserver = parseImageObserver(*image);
  }
  return Protocol(std::move(d));
}

Protocol loadProtocol(const std::filesystem::path& path) {
  return parseProtocol(readTextFile(path), path.string(), path.parent_path());
}

} // namespace depthcue::protocols
