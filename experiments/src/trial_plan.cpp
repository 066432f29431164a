#include "depthcue/experiments/trial_plan.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>
#include <utility>

namespace depthcue::experiments {

namespace {

using protocols::TrialOrder;

// One main trial before seeds and indices are assigned.
struct Slot {
  std::size_t condition = 0;
  int block = 0;
  std::optional<std::size_t> track;
};

void shuffleSlots(Random& rng, std::vector<Slot>& slots, std::size_t begin, std::size_t end) {
  rng.shuffle(std::span<Slot>(slots.data() + begin, end - begin));
}

// Main trials of a fixed design, grouped by block, before ordering.
std::vector<std::vector<Slot>> buildBlocks(const protocols::Protocol& protocol,
                                           const protocols::Design& design,
                                           std::size_t conditionCount) {
  std::vector<std::vector<Slot>> blocks;
  const auto reps = static_cast<std::size_t>(design.repetitions);
  auto addCondition = [&](std::vector<Slot>& block, std::size_t c, std::size_t count) {
    for (std::size_t r = 0; r < count; ++r) {
      block.push_back({c, 0, std::nullopt});
    }
  };
  if (design.blockBy) {
    const auto& factors = protocol.factors();
    std::size_t fi = 0;
    while (factors[fi].name != *design.blockBy) {
      ++fi;
    }
    // Conditions index with the last factor fastest: the level of factor fi in condition c is
    // (c / stride) mod levels, stride = product of the level counts after fi.
    std::size_t stride = 1;
    for (std::size_t f = fi + 1; f < factors.size(); ++f) {
      stride *= factors[f].levels.size();
    }
    const std::size_t levels = factors[fi].levels.size();
    blocks.resize(levels);
    for (std::size_t c = 0; c < conditionCount; ++c) {
      addCondition(blocks[(c / stride) % levels], c, reps);
    }
  } else if (design.order == TrialOrder::LatinSquare) {
    blocks.resize(conditionCount);
    for (std::size_t c = 0; c < conditionCount; ++c) {
      addCondition(blocks[c], c, reps);
    }
  } else {
    const auto count = static_cast<std::size_t>(design.blocks);
    blocks.resize(count);
    for (std::size_t b = 0; b < count; ++b) {
      for (std::size_t c = 0; c < conditionCount; ++c) {
        addCondition(blocks[b], c, reps / count);
      }
    }
  }
  return blocks;
}

std::vector<Slot> orderFixed(const protocols::Protocol& protocol, const protocols::Design& design,
                             std::size_t conditionCount, int subjectNumber, Random& rng,
                             std::optional<int>& latinRow) {
  std::vector<std::vector<Slot>> blocks = buildBlocks(protocol, design, conditionCount);
  std::vector<std::size_t> blockOrder(blocks.size());
  std::iota(blockOrder.begin(), blockOrder.end(), std::size_t{0});
  if (design.order == TrialOrder::LatinSquare) {
    const auto square = williamsSquare(static_cast<int>(blocks.size()));
    const int row = (subjectNumber - 1) % static_cast<int>(square.size());
    latinRow = row;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      blockOrder[i] = static_cast<std::size_t>(square[static_cast<std::size_t>(row)][i]);
    }
  }
  std::vector<Slot> slots;
  std::vector<std::size_t> blockSizes;
  for (std::size_t position = 0; position < blockOrder.size(); ++position) {
    const std::size_t begin = slots.size();
    for (Slot s : blocks[blockOrder[position]]) {
      s.block = static_cast<int>(position) + 1;
      slots.push_back(s);
    }
    blockSizes.push_back(slots.size() - begin);
    const bool shuffleBlock =
        design.order == TrialOrder::ShuffledWithinBlocks ||
        (design.order == TrialOrder::LatinSquare && design.shuffleWithinBlocks);
    if (shuffleBlock) {
      shuffleSlots(rng, slots, begin, slots.size());
    }
  }
  if (design.order == TrialOrder::Shuffled) {
    shuffleSlots(rng, slots, 0, slots.size());
    // Re-cut into consecutive blocks of the original sizes: block numbers are positional.
    std::size_t i = 0;
    for (std::size_t b = 0; b < blockSizes.size(); ++b) {
      for (std::size_t k = 0; k < blockSizes[b]; ++k, ++i) {
        slots[i].block = static_cast<int>(b) + 1;
      }
    }
  }
  return slots;
}

std::vector<Slot> orderAdaptive(const protocols::AdaptiveDesign& adaptive, Random& rng) {
  std::vector<Slot> slots;
  if (adaptive.interleave == protocols::Interleave::Alternate) {
    std::vector<int> left;
    for (const auto& t : adaptive.tracks) {
      left.push_back(t.maxTrials());
    }
    bool any = true;
    while (any) {
      any = false;
      for (std::size_t t = 0; t < adaptive.tracks.size(); ++t) {
        if (left[t] > 0) {
          --left[t];
          any = true;
          slots.push_back({adaptive.tracks[t].condition, 1, t});
        }
      }
    }
  } else {
    for (std::size_t t = 0; t < adaptive.tracks.size(); ++t) {
      for (int k = 0; k < adaptive.tracks[t].maxTrials(); ++k) {
        slots.push_back({adaptive.tracks[t].condition, 1, t});
      }
    }
    shuffleSlots(rng, slots, 0, slots.size());
  }
  return slots;
}

} // namespace

ExposureFrames exposureFrames(double durationMs, double refreshHz) {
  ExposureFrames e;
  e.requestedMs = durationMs;
  e.refreshHz = refreshHz;
  const double frames = std::round(durationMs * refreshHz / 1000.0);
  if (!(frames >= 1.0)) {
    throw InputError(fmt::format("exposure {} ms is less than one frame at {} Hz ({:.2f} ms)",
                                 durationMs, refreshHz, 1000.0 / refreshHz));
  }
  e.frames = static_cast<int>(frames);
  e.shownMs = static_cast<double>(e.frames) * 1000.0 / refreshHz;
  return e;
}

double displayFrameRateHz(const protocols::DisplayDescription& display) {
  return protocols::exposureFrameRateHz(display);
}

const std::string* PlannedCondition::level(std::string_view name) const {
  for (std::size_t i = 0; i < factors.size(); ++i) {
    if (factors[i] == name) {
      return &levels[i];
    }
  }
  return nullptr;
}

std::string PlannedCondition::label() const {
  std::string text;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    text += fmt::format("{}{}={}", i == 0 ? "" : ", ", factors[i], levels[i]);
  }
  return text;
}

int subjectNumberFromId(std::string_view subjectId) {
  std::size_t start = subjectId.size();
  while (start > 0 && subjectId[start - 1] >= '0' && subjectId[start - 1] <= '9') {
    --start;
  }
  const std::string_view digits = subjectId.substr(start);
  // Digits only (no sign), so parseInteger fails only on an empty text or one beyond an int.
  const std::optional<long long> parsed = parseInteger(digits);
  if (!parsed || !std::in_range<int>(*parsed)) {
    throw InputError(fmt::format(
        "subject id '{}' has no number (needed for counterbalancing and seeding)", subjectId));
  }
  const int number = static_cast<int>(*parsed);
  if (number == 0) {
    throw InputError(fmt::format("subject id '{}': the subject number must be >= 1", subjectId));
  }
  return number;
}

std::uint64_t sessionSeedFor(std::uint64_t protocolSeed, int subjectNumber) {
  return deriveStreamSeed(protocolSeed, static_cast<std::uint64_t>(subjectNumber));
}

std::vector<std::vector<int>> williamsSquare(int n) {
  if (n < 1) {
    throw DomainError(fmt::format("a Williams square needs n >= 1, got {}", n));
  }
  // Row 0: 0, 1, n−1, 2, n−2, ... (Williams 1949); row r adds r to every entry, mod n.
  std::vector<int> first;
  first.push_back(0);
  for (int k = 1; static_cast<int>(first.size()) < n; ++k) {
    first.push_back(k);
    if (static_cast<int>(first.size()) < n) {
      first.push_back(n - k);
    }
  }
  std::vector<std::vector<int>> rows;
  for (int r = 0; r < n; ++r) {
    std::vector<int> row;
    for (int v : first) {
      row.push_back((v + r) % n);
    }
    rows.push_back(std::move(row));
  }
  if (n % 2 == 1) {
    // An odd n needs the mirror square too for carry-over balance.
    for (int r = 0; r < n; ++r) {
      std::vector<int> row = rows[static_cast<std::size_t>(r)];
      std::reverse(row.begin(), row.end());
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

TrialPlan planTrials(const protocols::Protocol& protocol, int subjectNumber) {
  if (subjectNumber < 1) {
    throw InputError(fmt::format("subject number must be >= 1, got {}", subjectNumber));
  }
  TrialPlan plan;
  plan.subjectNumber = subjectNumber;
  plan.sessionSeed = sessionSeedFor(protocol.seed(), subjectNumber);
  plan.exposure =
      exposureFrames(protocol.exposure().durationMs, displayFrameRateHz(protocol.display()));

  std::vector<std::string> factorNames;
  for (const auto& f : protocol.factors()) {
    factorNames.push_back(f.name);
  }
  const auto conditions = protocol.conditions();
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    plan.conditions.push_back({c, factorNames, conditions[c]});
  }

  Random rng(deriveStreamSeed(plan.sessionSeed, kOrderStream));

  // Practice first: cycles of a fresh shuffle of all conditions.
  std::vector<Slot> practice;
  if (protocol.practice()) {
    std::vector<std::size_t> cycle(conditions.size());
    for (int p = 0; p < protocol.practice()->trials; ++p) {
      const std::size_t k = static_cast<std::size_t>(p) % cycle.size();
      if (k == 0) {
        std::iota(cycle.begin(), cycle.end(), std::size_t{0});
        rng.shuffle(std::span<std::size_t>(cycle));
      }
      practice.push_back({cycle[k], 0, std::nullopt});
    }
  }

  std::vector<Slot> main;
  if (protocol.design()) {
    main = orderFixed(protocol, *protocol.design(), conditions.size(), subjectNumber, rng,
                      plan.latinSquareRow);
  } else {
    main = orderAdaptive(*protocol.adaptive(), rng);
  }
  plan.blockCount = main.empty() ? 0 : main.back().block;

  std::size_t index = 0;
  for (const Slot& s : practice) {
    PlannedTrial t;
    t.index = index;
    t.block = 0;
    t.practice = true;
    t.condition = s.condition;
    t.seed = deriveTrialSeed(plan.sessionSeed, index);
    if (protocol.practice()->level) {
      t.fixedLevel = protocol.practice()->level;
    }
    plan.trials.push_back(t);
    ++index;
  }
  const auto& breaks = protocol.breaks();
  for (std::size_t m = 0; m < main.size(); ++m) {
    PlannedTrial t;
    t.index = index;
    t.block = main[m].block;
    t.condition = main[m].condition;
    t.track = main[m].track;
    t.seed = deriveTrialSeed(plan.sessionSeed, index);
    if (breaks && m > 0) {
      const bool byCount =
          breaks->everyTrials && m % static_cast<std::size_t>(*breaks->everyTrials) == 0;
      const bool byBlock = breaks->betweenBlocks && main[m].block != main[m - 1].block;
      t.breakBefore = byCount || byBlock;
    }
    plan.trials.push_back(t);
    ++index;
  }
  return plan;
}

} // namespace depthcue::experiments
