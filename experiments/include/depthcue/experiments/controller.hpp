#pragma once

// An experiment controller: turns a protocol's parameters and a planned trial into a
// TrialSpec (plain parameters plus the trial seed), generates the trial's scene from the spec
// (through stimuli/), says which response is expected, and scores answers. Controllers never
// render; the session hands their scenes to the renderer.
//
// The public functions are non-virtual: they check the controller's state (configured or
// not) and the arguments, then call the private hooks the four controllers implement.

#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace depthcue::experiments {

// Static facts about a controller, readable without an instance.
struct ControllerInfo {
  std::string_view id;          // what <experiment controller=".."> names
  std::string_view displayName; // e.g. "Depth discrimination"
  int protocolVersion = 1;      // the protocol format version it reads
  std::string_view summary;     // one line
};

enum class ParameterType { Real, Integer, Text, RealList, Flag };
std::string_view parameterTypeName(ParameterType type); // "real", "integer", ...

// One parameter a controller accepts in <experiment> (or as a factor of the same name), for
// checking and for listing. Values are checked by type: Real against `realRange`, Integer
// against `integerRange`, Text against `choices`, RealList (space-separated) against
// `realRange` and `listCount` (0: any count >= 1), Flag as true/false.
struct ParameterInfo {
  std::string_view name{};
  ParameterType type = ParameterType::Real;
  protocols::NumberRange realRange = protocols::NumberRange::any();
  protocols::IntegerRange integerRange{};
  std::vector<std::string_view> choices{};
  std::size_t listCount = 0;
  std::string_view defaultValue{}; // empty: required, or derived from the display (see text)
  bool required = false;
  std::string_view unit{}; // "mm", "deg/s", ""
  std::string_view description{};
  bool drivable = false; // may be a stimulus level (a factor or an adaptive track drives it)

  // "> 0", "xray | mip", "3 numbers >= 0", "true | false".
  std::string rangeText() const;
};

// What a trial shows and how it is answered, resolved from the protocol: plain values only.
struct TrialSpec {
  std::size_t trialIndex = 0;
  std::uint64_t seed = 0;
  int block = 0;
  bool practice = false;
  std::size_t condition = 0;
  std::vector<std::pair<std::string, std::string>> conditionLevels; // factor, level
  std::optional<double> level;                                      // the stimulus level
  std::string adaptive;                                             // track id, "" when none
  // Every controller parameter's effective value for this trial, in the controller's
  // parameter order, as canonical text ({:.17g} for numbers).
  std::vector<std::pair<std::string, std::string>> parameters;

  const std::string* parameter(std::string_view name) const;
};

// How the volume of a scene is to be drawn (plain data; the session maps it to the ray
// caster's options). Scenes without volumes ignore it.
enum class VolumeStyle { None, XRay, Mip };

struct PreparedTrial {
  stimuli::Scene scene;
  VolumeStyle volumeStyle = VolumeStyle::None;
  double xrayScalePerMm = 0.01;
  std::string expected;                // the correct response; "" when nothing is scored
  std::optional<int> expectedNumber;   // counting tasks: the true count
  std::optional<double> stimulusLevel; // recorded in the results (e.g. depth in mm)
};

struct Answer {
  // Most answers are a response and perhaps a reaction time; the rest is filled in by name.
  Answer(std::string response_ = {}, std::optional<double> reactionTimeMs_ = {})
      : response(std::move(response_)), reactionTimeMs(reactionTimeMs_) {}

  std::string response;                 // a response name, or the number as text
  std::optional<double> reactionTimeMs; // from the stimulus's first flip; empty: not measured
  // A person's answer (the subject window): the event's time on the session clock, response
  // keys pressed before the stimulus's first flip (they do not answer), and the 2D monitor's
  // mouse rotation during the trial.
  std::optional<double> responseS;
  std::optional<int> earlyResponses;
  std::optional<double> rotationDeg;
  std::optional<double> rotationMs;
};

struct Score {
  std::optional<bool> correct;     // empty when there is nothing to score
  std::optional<double> errorSize; // counting tasks: |answer − truth|
};

class Controller {
public:
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  const ControllerInfo& info() const { return info_; }
  std::span<const ParameterInfo> parameters() const { return parameters_; }

  // Reads and checks the protocol's parameters and factors against this controller. Throws
  // XmlError at the parameter's or factor's location ("file:line:column: parameter
  // 'baseSizeMm': ..."), including for unknown parameters and missing required ones. May be
  // called again with another protocol; the controller keeps its own copy of the protocol.
  void configure(const protocols::Protocol& protocol);
  bool configured() const { return protocol_ != nullptr; }

  // The spec of a planned trial; `adaptiveLevel` is the level its track hands out (required
  // exactly when the trial has a track). Asserts configure() was called.
  TrialSpec specify(const TrialPlan& plan, const PlannedTrial& trial,
                    std::optional<double> adaptiveLevel) const;
  // Generates the trial's scene and expected response from the spec alone (re-rendering a
  // trial needs nothing else).
  PreparedTrial prepare(const TrialSpec& spec) const;
  // Throws what prepare() would throw for the trial where the controller can find that out
  // cheaply (branch counting places its branches: a structure too dense for its minimum
  // distance); does nothing for the others. validate and run call it for every planned trial
  // before a session file exists (checkPlannedTrials), so neither accepts what cannot run.
  void checkTrial(const TrialSpec& spec) const;
  // Scores an answer. Throws InputError "trial N: response 'x' is not one of: left, right"
  // for a response the protocol does not define.
  Score score(const PreparedTrial& trial, const Answer& answer) const;
  // False for experiments without a subject answer (focus squares).
  bool asksForAnswer() const { return doAsksForAnswer(); }
  // Experiments whose evidence is images rather than answers (focus squares) name the folder
  // a session saves each trial's first frame in; nullopt: no images.
  std::optional<std::string> evidenceImagesName(const TrialSpec& spec) const {
    return doEvidenceImagesName(spec);
  }

protected:
  Controller(ControllerInfo info, std::vector<ParameterInfo> parameters)
      : info_(info), parameters_(std::move(parameters)) {}

  const protocols::Protocol& protocol() const { return *protocol_; }

private:
  // Extra checks after the generic ones (parameters known, typed, in range, required ones
  // present); throw XmlError at a location of the protocol.
  virtual void doConfigure() {}
  // The value of a parameter that neither the protocol nor a default gives, derived from the
  // protocol (e.g. the viewing distance from the display), as canonical text; nullopt: none.
  virtual std::optional<std::string> doDerivedValue(std::string_view name) const;
  // Factors that are not parameters but that the controller reads (focus-squares:
  // focusSetting).
  virtual bool doAcceptsFactor(std::string_view name) const;
  virtual PreparedTrial doPrepare(const TrialSpec& spec) const = 0;
  virtual void doCheckTrial(const TrialSpec&) const {}
  virtual Score doScore(const PreparedTrial& trial, const Answer& answer) const = 0;
  virtual bool doAsksForAnswer() const { return true; }
  virtual std::optional<std::string> doEvidenceImagesName(const TrialSpec&) const {
    return std::nullopt;
  }

  // Canonical text of a raw value of parameter `info` (throws at raw's location).
  static std::string canonical(const ParameterInfo& info, const protocols::RawParameter& raw);
  const ParameterInfo* find(std::string_view name) const;
  std::string knownNames() const;

  ControllerInfo info_;
  std::vector<ParameterInfo> parameters_;
  // A copy: the controller stays valid after the caller's Protocol is gone.
  std::shared_ptr<const protocols::Protocol> protocol_;
};

// ---- the registry (controller_registry.cpp) ---------------------------------------------------

struct ControllerEntry {
  ControllerInfo info;
  std::unique_ptr<Controller> (*make)();
};

// Every built-in controller, in one list.
std::span<const ControllerEntry> controllerRegistry();
// A new controller for `id`. Throws InputError "unknown experiment controller 'x' (known:
// rotating-cylinder, focus-squares, depth-discrimination, branch-counting)".
std::unique_ptr<Controller> makeController(std::string_view id);

// Canonical text of a number in a spec ({:.17g}).
std::string specNumber(double value);
// Parses canonical spec text back (core's parseDouble); StateError "specToNumber: ..." when it
// is not a number (spec text is the controller's own, so that is a bug, not bad input).
double specToNumber(std::string_view text);

} // namespace depthcue::experiments
