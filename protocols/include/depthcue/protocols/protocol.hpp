#pragma once

// The experiment protocol format (protocols/schema/protocol.xsd): one versioned XML file per
// experiment design, `<depthcue-protocol version="1">`, parsed once into a validated,
// immutable Protocol. Every problem is reported as one line "file:line:column: ..."; an
// optional attribute that is left out takes the default written in the schema (and repeated
// next to its field below), never an undocumented one.
//
// protocols/ does not know the experiments: the controller's parameters are kept as raw,
// located values (RawParameter) and checked by the controller the protocol names.

#include "depthcue/core/error.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/protocols/value_range.hpp"
#include "depthcue/protocols/xml_error.hpp"

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace depthcue::protocols {

// The protocol format versions this build reads.
inline constexpr int kProtocolFormatVersion = 1;

// How large a plan a protocol may ask for. A few kilobytes of XML can name millions of
// conditions (3 factors of 256 levels: 16.7 million; 7 factors of 512 to 1024 levels: 2^64,
// which wraps to 0 in a size_t), and the plan, each condition's level names and the results
// grow with them. 10 000 conditions and 100 000 trials (27 hours at one trial a second) are
// beyond any session a person sits through; the plan then holds under 10 MB (one small record
// per trial) and the condition table well under 100 MB. A protocol past either limit is refused
// where it is read, at the factor, the repetitions, the <adaptive> tracks or the practice that
// passes it.
inline constexpr std::size_t kMaxConditions = 10000;
inline constexpr std::size_t kMaxSessionTrials = 100000;

// One `<parameter name=".." value=".."/>` as written, with the element's position, so the
// controller that reads it reports "file:line:column: parameter 'baseSizeMm': ...".
struct RawParameter {
  std::string name;
  std::string value;
  std::string location; // "file:line:column" of the <parameter> element

  // Throws XmlError "location: parameter 'name': message".
  [[noreturn]] void fail(std::string_view message) const;
  // The value as a number (whole text, core's parseDouble / parseInteger) within `range`.
  double number(const NumberRange& range) const;
  long long integer(const IntegerRange& range) const;
  // Space-separated numbers, each within `range`; `count` (when given) is checked exactly.
  std::vector<double> numbers(const NumberRange& range,
                              std::optional<std::size_t> count = std::nullopt) const;
  // "true" or "false".
  bool flag() const;
  // One of `choices` exactly; returns its index.
  std::size_t choice(std::initializer_list<std::string_view> choices) const;
};

// A factor of the design and its levels (text, as written; controllers interpret them).
struct Factor {
  std::string name;
  std::vector<std::string> levels; // at least one, unique
  std::string location;
};

// How the main trials are ordered (see the trial plan, experiments/trial_plan.hpp, for the
// exact algorithms).
enum class TrialOrder { Sequential, Shuffled, ShuffledWithinBlocks, LatinSquare };
inline constexpr EnumNames<TrialOrder, 4> trialOrderName{
    {"sequential", "shuffled", "shuffled-within-blocks", "latin-square"}};

// <design repetitions=".." order=".." blocks=".." blockBy=".." shuffleWithinBlocks=".."/>
// Used when the protocol has no <adaptive> element.
struct Design {
  int repetitions = 1;                       // trials per condition, >= 1 (required)
  TrialOrder order = TrialOrder::Sequential; // required
  // Blocks: either one block per level of factor `blockBy` (conditions of the other factors
  // inside), or `blocks` equal blocks each holding repetitions / blocks repetitions of every
  // condition (repetitions must divide). Schema default: blocks = 1, no blockBy.
  int blocks = 1;
  std::optional<std::string> blockBy;
  // latin-square only: shuffle the trials inside each block. Schema default: false.
  bool shuffleWithinBlocks = false;
};

// <practice trials="K" level=".."/>: K practice trials before the first block.
struct Practice {
  int trials = 0;              // >= 1
  std::optional<double> level; // the stimulus level shown in practice (adaptive: required)
};

// Screens shown by the session (text as written; "\n" in the attribute is kept as is).
struct Screens {
  std::optional<std::string> instructions;  // <instructions text=".."/>: before the first trial
  std::optional<std::string> afterPractice; // <after-practice text=".."/>
  std::optional<std::string> end;           // <end text=".."/>
  // <screens continueKey="..">: the key that leaves a screen (a key name, key_names.hpp);
  // schema default Space.
  std::string continueKey = "Space";
};

// <break everyTrials="N" betweenBlocks="true|false" text=".."/>: a break screen before main
// trial number k·N + 1 (k >= 1, counting main trials only) and/or before every block but the
// first. Schema default: betweenBlocks = false; at least one of the two must ask for breaks.
struct BreakRule {
  std::optional<int> everyTrials;
  bool betweenBlocks = false;
  std::string text;
};

enum class AfterExposure { Black, Hold };
// "black" (blank screen until the answer), "hold" (last frame stays).
inline constexpr EnumNames<AfterExposure, 2> afterExposureName{{"black", "hold"}};

// <exposure durationMs=".." after="black|hold"/>. The number of frames shown is
// round(durationMs · refreshHz / 1000) (ties away from zero) at the display's refresh rate,
// and must be >= 1 (see experiments::exposureFrames).
struct Exposure {
  double durationMs = 0.0;                    // > 0 (required)
  AfterExposure after = AfterExposure::Black; // required
};

// The rate at which whole images reach the viewer, used to turn exposures into frames:
// monitor and stereo refreshHz; light field: framelet refreshHz / framelets per 3D frame
// (a 3D frame needs all of its framelets: 75 Hz / 6 = 12.5 Hz for the seed display; with
// <outputs>, the most framelets one output carries: 75 Hz / 3 on two outputs of three).
double exposureFrameRateHz(const DisplayDescription& display);

// <responses>: response names (what controllers score) mapped to keys, or one number input.
struct KeyResponse {
  std::string name; // e.g. "left"
  std::string key;  // e.g. "Left", "F" (a key name for the GUI; unique)
};
struct NumberResponse {
  std::string name; // e.g. "corners"
  long long min = 0;
  long long max = 0; // >= min
};
struct ResponseMapping {
  std::vector<KeyResponse> keys;        // unique names and keys
  std::optional<NumberResponse> number; // either keys or a number, not both
  bool empty() const { return keys.empty() && !number; }
  // Null when `name` is not a key response.
  const KeyResponse* key(std::string_view name) const;
};

// Adaptive procedures. Levels are in the units of the driven parameter.
enum class StepScale { Linear, Log10 };
// "linear" (level ± step), "log" (level · 10^(±step), levels must stay > 0).
inline constexpr EnumNames<StepScale, 2> stepScaleName{{"linear", "log"}};

// <staircase id=".." parameter=".." start=".." up="n" down="m" stepSizes="s1 s2 .."
//   scale="linear|log" min=".." max=".." stopReversals=".." maxTrials=".."
//   thresholdReversals="K" condition="factor=level,.."/>
// n consecutive wrong answers move the level up (easier) by the current step, m consecutive
// correct ones move it down (harder); the step is stepSizes[min(reversals, count − 1)]. The
// level is clamped to [min, max]. It stops after stopReversals reversals or maxTrials trials,
// whichever comes first; the threshold is the mean of the levels at the last K reversals
// (K left out: kDefaultThresholdReversals, or stopReversals when smaller).
struct StaircaseDefinition {
  std::string id;
  std::string parameter;
  double start = 0.0;
  int up = 1;
  int down = 1;
  std::vector<double> stepSizes;       // > 0
  StepScale scale = StepScale::Linear; // schema default: linear
  double min = 0.0;
  double max = 0.0;
  std::optional<int> stopReversals; // at least one of stopReversals / maxTrials (maxTrials is
  int maxTrials = 0;                // required: it sizes the trial plan)
  int thresholdReversals = 0;       // K >= 1, <= stopReversals when that is given
  std::string location;
};

// A staircase's thresholdReversals when the protocol leaves it out: 6, or stopReversals when
// that is smaller.
inline constexpr int kDefaultThresholdReversals = 6;

enum class QuestPlacement { Mean, Mode, Quantile };
inline constexpr EnumNames<QuestPlacement, 3> questPlacementName{{"mean", "mode", "quantile"}};

// <quest id=".." parameter=".." startLevel=".." startSdLog10=".." beta=".." delta=".."
//   gamma=".." pThreshold=".." grainLog10=".." rangeLog10=".." placement="mean|mode|quantile"
//   quantile=".." min=".." max=".." maxTrials=".." condition=".."/>
// Watson & Pelli (1983): see experiments/quest.hpp. Levels > 0; the posterior is over
// log10(level). Schema defaults: beta 3.5, delta 0.01, pThreshold 0.82, grainLog10 0.01,
// rangeLog10 5, placement mean; quantile is required with placement="quantile" only.
struct QuestDefinition {
  std::string id;
  std::string parameter;
  double startLevel = 0.0;   // prior mode (threshold guess), > 0
  double startSdLog10 = 0.0; // prior SD in log10 units, > 0
  double beta = 3.5;
  double delta = 0.01;
  double gamma = 0.5; // required (the guess rate of the task)
  double pThreshold = 0.82;
  double grainLog10 = 0.01;
  double rangeLog10 = 5.0;
  QuestPlacement placement = QuestPlacement::Mean;
  std::optional<double> quantile;
  double min = 0.0; // bounds of the level handed out, 0 < min < max
  double max = 0.0;
  int maxTrials = 0;
  std::string location;
};

// One adaptive track, bound to one condition (index into Protocol::conditions(), 0 when the
// protocol has no factors).
struct AdaptiveTrack {
  std::variant<StaircaseDefinition, QuestDefinition> procedure;
  std::size_t condition = 0;

  const std::string& id() const;
  const std::string& parameter() const;
  int maxTrials() const;
};

enum class Interleave { Alternate, Random };
// "alternate" (round robin in document order), "random" (seeded shuffle of all track trials).
inline constexpr EnumNames<Interleave, 2> interleaveName{{"alternate", "random"}};

// <adaptive interleave="..">: used instead of <design>.
struct AdaptiveDesign {
  Interleave interleave = Interleave::Alternate; // required
  std::vector<AdaptiveTrack> tracks;             // at least one, unique ids
};

enum class ModelShape { Gauss, Logistic, Weibull };
// The shapes of analysis::PsychometricShape.
inline constexpr EnumNames<ModelShape, 3> modelShapeName{{"gauss", "logistic", "weibull"}};

// P(correct) = guess + (1 − guess − lapse)·F((level − mu) / sigma) (Weibull: mu = α, sigma = β).
struct ModelPsychometric {
  ModelShape shape = ModelShape::Gauss;
  double mu = 0.0;
  double sigma = 1.0; // > 0
  double guess = 0.0; // [0, 1)
  double lapse = 0.0; // [0, 1), guess + lapse < 1
};
// A fixed probability of a correct answer, for tasks without a stimulus level.
struct ModelAccuracy {
  double pCorrect = 0.0; // [0, 1]
};
enum class ReactionTimeDistribution { LogNormal };
// Reaction time: ln(rt / medianMs) ~ Normal(0, spread²).
struct ModelReactionTime {
  ReactionTimeDistribution distribution = ReactionTimeDistribution::LogNormal;
  double medianMs = 0.0; // > 0
  double spread = 0.0;   // >= 0, σ of ln RT
};

// <model-observer display="light-field|monitor-2d|stereo-monitor" seed="..">
//   <psychometric .../> | <accuracy pCorrect=".."/>, <reaction-time .../>, <parameter .../>*
// One per display kind at most. Everything a headless run needs.
struct ModelObserverDefinition {
  DisplayKind display = DisplayKind::Monitor2d;
  std::uint64_t seed = 0;
  std::variant<ModelPsychometric, ModelAccuracy> answer;
  ModelReactionTime reactionTime;
  std::vector<RawParameter> parameters; // controller-specific extras
  std::string location;
};

// <image-observer seed=".." disparityNoiseArcsec=".." speedWeberFraction=".."
//                 eyeSeparationMm=".." headSpeedMmPerS=".."/>: the image-computable
// observer's few parameters (experiments/image_observer.hpp), the same on every display; the
// seed is required, the rest optional. Without the element `--observer image` takes these
// defaults and the protocol's seed.
struct ImageObserverDefinition {
  std::uint64_t seed = 0;
  // The noise of each disparity (and parallax) measurement, from human stereoacuity.
  double disparityNoiseArcsec = 30.0;
  // The noise of comparing two speeds, as a fraction of their mean.
  double speedWeberFraction = 0.07;
  double eyeSeparationMm = 65.0; // light field: the simulated eyes (a stereo monitor's
                                 // images come from its own eye separation)
  double headSpeedMmPerS = 0.0;  // light field: sideways head motion during the exposure
  std::string location;          // "" when the protocol has no element
};

// Overrides applied to the named display file (each optional; one that does not apply to the
// display's kind is an error at its attribute).
struct DisplayOverrides {
  std::optional<double> viewingDistanceMm; // monitor-2d, stereo-monitor
  std::optional<double> refreshHz;         // any kind (light field: the framelet rate)
  std::optional<double> eyeSeparationMm;   // stereo-monitor
  std::optional<double> viewerYMm;         // light-field design viewer
  std::optional<double> viewerZMm;         // light-field design viewer
};

// One parsed protocol. Immutable: built only by loadProtocol()/parseProtocol().
class Protocol {
public:
  struct Data {
    std::string name;                  // <depthcue-protocol name="..">
    std::string sourceName;            // the file as given
    std::string sha256;                // of the protocol file's bytes, lowercase hex
    std::string controller;            // <experiment controller="..">
    SourceLocation experimentLocation; // of <experiment>
    // Of <exposure durationMs>, for the check on another display (withDisplay).
    SourceLocation exposureDurationLocation;
    std::vector<RawParameter> parameters;
    std::filesystem::path displayFile; // resolved against the protocol's folder
    std::string displaySha256;
    DisplayOverrides displayOverrides;
    std::optional<DisplayDescription> display; // with the overrides applied
    std::vector<Factor> factors;
    std::optional<Design> design;
    std::optional<AdaptiveDesign> adaptive;
    std::optional<Practice> practice;
    Screens screens;
    std::optional<BreakRule> breaks;
    Exposure exposure;
    ResponseMapping responses;
    std::uint64_t seed = 0; // <seed value=".."/>, 0 .. 2^64 − 1
    std::vector<ModelObserverDefinition> modelObservers;
    std::optional<ImageObserverDefinition> imageObserver;
  };

  explicit Protocol(Data data) : data_(std::move(data)) {}

  const std::string& name() const { return data_.name; }
  const std::string& sourceName() const { return data_.sourceName; }
  const std::string& sha256() const { return data_.sha256; }
  const std::string& controller() const { return data_.controller; }
  // Where <experiment> is (file, line, column), for controller errors about missing
  // parameters: `error.withLocation(protocol.experimentSourceLocation())`.
  const SourceLocation& experimentSourceLocation() const { return data_.experimentLocation; }
  // The same as "file:line:column", for messages still written as one string.
  std::string experimentLocation() const { return data_.experimentLocation.text(); }
  const std::vector<RawParameter>& parameters() const { return data_.parameters; }
  // Null when not given.
  const RawParameter* parameter(std::string_view name) const;

  const std::filesystem::path& displayFile() const { return data_.displayFile; }
  const std::string& displaySha256() const { return data_.displaySha256; }
  const DisplayOverrides& displayOverrides() const { return data_.displayOverrides; }
  const DisplayDescription& display() const { return *data_.display; }

  const std::vector<Factor>& factors() const { return data_.factors; }
  // The full crossing of the factors, in document order with the last factor varying
  // fastest; one empty condition when there are no factors. Each entry: one level per factor.
  std::vector<std::vector<std::string>> conditions() const;

  const std::optional<Design>& design() const { return data_.design; }
  const std::optional<AdaptiveDesign>& adaptive() const { return data_.adaptive; }
  const std::optional<Practice>& practice() const { return data_.practice; }
  const Screens& screens() const { return data_.screens; }
  const std::optional<BreakRule>& breaks() const { return data_.breaks; }
  const Exposure& exposure() const { return data_.exposure; }
  const ResponseMapping& responses() const { return data_.responses; }
  std::uint64_t seed() const { return data_.seed; }
  const std::vector<ModelObserverDefinition>& modelObservers() const {
    return data_.modelObservers;
  }
  // <image-observer>, or its defaults with the protocol's seed when there is none.
  ImageObserverDefinition imageObserver() const;
  // The model observer for a display kind; null when the protocol has none for it.
  const ModelObserverDefinition* modelObserver(DisplayKind kind) const;

  // The same protocol on another display (`depthcue run --display FILE`): the file's own
  // values, without the protocol's overrides. The exposure is checked again at that display's
  // frame rate (XmlError at <exposure durationMs> when it is less than half a frame there).
  Protocol withDisplay(DisplayDescription display, std::string displaySha256) const;

  const Data& data() const { return data_; }

private:
  Data data_;
};

// Reads a protocol and the display file it names. Throws IoError when a file cannot be read
// and XmlError (file:line:column) for anything malformed, unknown, missing, out of range or
// inconsistent.
Protocol loadProtocol(const std::filesystem::path& path);
// Parses protocol XML held in memory; the display file resolves against `baseDirectory`.
Protocol parseProtocol(std::string xml, std::string sourceName,
                       const std::filesystem::path& baseDirectory);

} // namespace depthcue::protocols
