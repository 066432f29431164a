#include "depthcue/experiments/adaptive_tracks.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <fmt/format.h>

namespace depthcue::experiments {

AdaptiveTracks::AdaptiveTracks(const protocols::Protocol& protocol) {
  if (!protocol.adaptive()) {
    return;
  }
  for (const protocols::AdaptiveTrack& t : protocol.adaptive()->tracks) {
    definitions_.push_back(t);
    if (const auto* s = std::get_if<protocols::StaircaseDefinition>(&t.procedure)) {
      tracks_.emplace_back(Staircase(*s));
    } else {
      tracks_.emplace_back(Quest(std::get<protocols::QuestDefinition>(t.procedure)));
    }
  }
}

const std::string& AdaptiveTracks::id(std::size_t track) const {
  return definitions_.at(track).id();
}

const std::string& AdaptiveTracks::parameter(std::size_t track) const {
  return definitions_.at(track).parameter();
}

double AdaptiveTracks::level(std::size_t track) const {
  return std::visit([](const auto& t) { return t.level(); }, tracks_.at(track));
}

void AdaptiveTracks::record(std::size_t track, bool correct) {
  auto& t = tracks_.at(track);
  if (auto* s = std::get_if<Staircase>(&t)) {
    s->record(correct);
  } else {
    Quest& q = std::get<Quest>(t);
    q.record(q.level(), correct);
  }
}

bool AdaptiveTracks::finished(std::size_t track) const {
  return std::visit([](const auto& t) { return t.finished(); }, tracks_.at(track));
}

bool AdaptiveTracks::allFinished() const {
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (!finished(i)) {
      return false;
    }
  }
  return true;
}

int AdaptiveTracks::trials(std::size_t track) const {
  return std::visit([](const auto& t) { return t.trials(); }, tracks_.at(track));
}

std::optional<double> AdaptiveTracks::threshold(std::size_t track) const {
  if (const Staircase* s = staircase(track)) {
    return s->threshold();
  }
  return quest(track)->threshold();
}

std::optional<double> AdaptiveTracks::thresholdSdLog10(std::size_t track) const {
  if (const Quest* q = quest(track)) {
    return q->sdLog10();
  }
  return std::nullopt;
}

const Staircase* AdaptiveTracks::staircase(std::size_t track) const {
  return std::get_if<Staircase>(&tracks_.at(track));
}

const Quest* AdaptiveTracks::quest(std::size_t track) const {
  return std::get_if<Quest>(&tracks_.at(track));
}

std::string AdaptiveTracks::serialize() const {
  std::string text;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    text += fmt::format("{}{}={}", i == 0 ? "" : "|", id(i),
                        std::visit([](const auto& t) { return t.serialize(); }, tracks_[i]));
  }
  return text;
}

void AdaptiveTracks::restore(std::string_view state) {
  std::vector<std::optional<std::string>> states(tracks_.size());
  std::size_t start = 0;
  while (!state.empty() && start <= state.size()) {
    const std::size_t bar = std::min(state.find('|', start), state.size());
    const std::string_view item = state.substr(start, bar - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      throw InputError(fmt::format("{} is not <track id>=<state>", quotedShortText(item)));
    }
    const std::string_view trackId = item.substr(0, eq);
    std::size_t found = tracks_.size();
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (id(i) == trackId) {
        found = i;
      }
    }
    if (found == tracks_.size()) {
      throw InputError(fmt::format("unknown track {}", quotedShortText(trackId)));
    }
    if (states[found]) {
      throw InputError(fmt::format("track {} appears twice", quotedShortText(trackId)));
    }
    states[found] = std::string(item.substr(eq + 1));
    start = bar + 1;
  }
  std::vector<std::variant<Staircase, Quest>> restored;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (!states[i]) {
      throw InputError(fmt::format("track '{}' is missing", id(i)));
    }
    const auto& procedure = definitions_[i].procedure;
    if (const auto* s = std::get_if<protocols::StaircaseDefinition>(&procedure)) {
      restored.emplace_back(Staircase::restore(*s, *states[i]));
    } else {
      restored.emplace_back(
          Quest::restore(std::get<protocols::QuestDefinition>(procedure), *states[i]));
    }
  }
  tracks_ = std::move(restored);
}

} // namespace depthcue::experiments
