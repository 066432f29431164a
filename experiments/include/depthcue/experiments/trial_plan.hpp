#pragma once

// The trial plan of one session: every trial it will run, in run order, derived only from the
// protocol, the subject number and the session seed — so any trial can be regenerated and a
// resumed session continues with identical stimuli.
//
// Seeds:
//   sessionSeed = deriveStreamSeed(protocol seed, subjectNumber)
//   trial seed  = deriveTrialSeed(sessionSeed, trial index)       (core/random.hpp)
//   order RNG   = Random(deriveStreamSeed(sessionSeed, kOrderStream))
// Trial indices count every trial in run order from 0, practice included.
//
// Conditions: the crossing of the factors (Protocol::conditions(): document order, last
// factor fastest); condition c has index c.
//
// Practice (if any) comes first, block 0: trial p (0-based) takes condition perm_k[p mod C]
// where k = p div C and perm_k is the k-th shuffle of 0..C−1 drawn from the order RNG (each
// cycle of C practice trials shows every condition once).
//
// Main trials, fixed design (<design>):
//   1. Blocks. blockBy = F: one block per level of F in document order, holding the
//      conditions with that level; otherwise `blocks` = B blocks, block b holding
//      repetitions / B repetitions of every condition. latin-square without blockBy: every
//      condition is its own block (B must be 1).
//   2. Inside a block, sequential order is condition-major: each condition's repetitions
//      back to back, conditions in index order (a factor with decreasing levels gives
//      decreasing levels over trials).
//   3. Order: sequential — blocks in order; shuffled-within-blocks — blocks in order, each
//      block's trials shuffled (Random::shuffle, blocks in order); shuffled — all main trials
//      shuffled together, then cut into consecutive blocks of the original block sizes (not
//      allowed with blockBy); latin-square — blocks in the order of row r of the Williams
//      square of the block count n, r = (subjectNumber − 1) mod rows, rows = n for even n
//      and 2n for odd n; with shuffleWithinBlocks each block's trials are then shuffled.
//   All shuffles happen after the practice draws, in the order written above.
// Main trials, adaptive design (<adaptive>): each track contributes maxTrials trials (its
//   cap); alternate — round robin over the tracks in document order, skipping tracks whose
//   trials are used up; random — the list of all track trials (track-major) shuffled. One
//   block. At run time a trial whose track has finished is skipped (its index and seed stay
//   reserved, so resuming gives the same seeds).
// Breaks: breakBefore is set on main trial m (0-based among main trials) when
//   everyTrials = N and m > 0 and m mod N = 0, or betweenBlocks and the trial starts a block
//   other than the first.

#include "depthcue/protocols/protocol.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::experiments {

// Stream id of the order RNG (ASCII "order").
inline constexpr std::uint64_t kOrderStream = 0x6F72646572ULL;

// An exposure duration turned into whole frames at a refresh rate.
struct ExposureFrames {
  double requestedMs = 0.0;
  double refreshHz = 0.0;
  int frames = 0;       // round(requestedMs · refreshHz / 1000), ties away from zero
  double shownMs = 0.0; // frames · 1000 / refreshHz
};
// Throws InputError when the duration gives fewer than one frame
// ("exposure 5 ms is less than one frame at 60 Hz (16.67 ms)").
ExposureFrames exposureFrames(double durationMs, double refreshHz);

// The refresh rate used for exposures: monitor / stereo refreshHz, light field framelet
// refreshHz divided by the framelets per 3D frame (a 3D frame needs all of them).
double displayFrameRateHz(const protocols::DisplayDescription& display);

struct PlannedCondition {
  std::size_t index = 0;
  std::vector<std::string> factors; // names, as in the protocol
  std::vector<std::string> levels;  // one per factor
  // The level of factor `name`; null when the protocol has no such factor.
  const std::string* level(std::string_view name) const;
  // "rendering=xray, speed=fast"; "" when there are no factors.
  std::string label() const;
};

struct PlannedTrial {
  std::size_t index = 0; // run order, from 0, practice included
  int block = 0;         // 0: practice; main blocks from 1
  bool practice = false;
  std::size_t condition = 0; // into TrialPlan::conditions
  std::uint64_t seed = 0;    // deriveTrialSeed(sessionSeed, index)
  // Adaptive designs: the track (into Protocol::adaptive()->tracks) giving the level.
  std::optional<std::size_t> track;
  // Practice of an adaptive design: the protocol's practice level.
  std::optional<double> fixedLevel;
  bool breakBefore = false;
};

struct TrialPlan {
  int subjectNumber = 0;
  std::uint64_t sessionSeed = 0;
  std::optional<int> latinSquareRow; // latin-square order only
  ExposureFrames exposure;
  std::vector<PlannedCondition> conditions;
  std::vector<PlannedTrial> trials;
  int blockCount = 0; // main blocks
};

// The subject number used for counterbalancing and seeding: the id itself when it is a whole
// number, else its trailing digits ("S07" → 7). Throws InputError when there are none or the
// number is 0 ("subject id 'abc' has no number (needed for counterbalancing and seeding)").
int subjectNumberFromId(std::string_view subjectId);

// sessionSeed = deriveStreamSeed(protocolSeed, subjectNumber).
std::uint64_t sessionSeedFor(std::uint64_t protocolSeed, int subjectNumber);

// The plan for a subject (number >= 1). Throws InputError for exposure problems.
TrialPlan planTrials(const protocols::Protocol& protocol, int subjectNumber);

// Williams design: n >= 1 rows (n even) or 2n rows (n odd) of a permutation of 0..n−1, every
// item once per row and once per column (per square), and for even n every ordered pair of
// distinct items adjacent exactly once (for odd n, exactly twice over the 2n rows).
// Row 0 is 0, 1, n−1, 2, n−2, ...; row r adds r mod n to every entry; for odd n rows n..2n−1
// are rows 0..n−1 reversed.
std::vector<std::vector<int>> williamsSquare(int n);

} // namespace depthcue::experiments
