#pragma once

// The interleaved adaptive procedures of one session (a protocol's <adaptive> tracks), in
// document order. A planned trial names its track (PlannedTrial::track); the session asks
// level(track), shows it, then record(track, correct). A trial whose track has finished is
// skipped.

#include "depthcue/experiments/quest.hpp"
#include "depthcue/experiments/staircase.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace depthcue::experiments {

class AdaptiveTracks {
public:
  // Empty when the protocol has no <adaptive>.
  explicit AdaptiveTracks(const protocols::Protocol& protocol);

  std::size_t size() const { return tracks_.size(); }
  const std::string& id(std::size_t track) const;
  const std::string& parameter(std::size_t track) const;
  double level(std::size_t track) const;
  // Records an answer given at level(track).
  void record(std::size_t track, bool correct);
  bool finished(std::size_t track) const;
  bool allFinished() const;
  int trials(std::size_t track) const;
  // Staircase: mean of the last K reversals (nullopt before K); QUEST: posterior mean.
  std::optional<double> threshold(std::size_t track) const;
  // QUEST only: posterior SD of log10 threshold.
  std::optional<double> thresholdSdLog10(std::size_t track) const;

  const Staircase* staircase(std::size_t track) const;
  const Quest* quest(std::size_t track) const;

  // All tracks' states, one line: "<id>=<state>|<id>=<state>..." (states from
  // Staircase/Quest::serialize, which contain no '|' or '=').
  std::string serialize() const;
  // Restores every track from serialize()'s text for the same protocol. Throws InputError
  // when an id is unknown or missing or a state is malformed, with a bare message ("unknown
  // track 'z'"): the caller knows where the text came from and adds that (withLocation).
  void restore(std::string_view state);

private:
  std::vector<std::variant<Staircase, Quest>> tracks_;
  std::vector<protocols::AdaptiveTrack> definitions_;
};

} // namespace depthcue::experiments
