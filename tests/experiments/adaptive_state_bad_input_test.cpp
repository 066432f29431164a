// The bad-input table of the adaptive-state reader (issue 18): the adaptive_state cell of a
// session file, from which --resume restores every staircase and QUEST track. A damaged or
// edited cell must fail with one message (the resume adds "FILE:LINE: column
// 'adaptive_state': " before it), in bounded memory and time: each case restores in a child
// whose address space may grow 512 MiB and which is killed after 20 s.

#include "child_process.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

using depthcue::experiments::AdaptiveTracks;

namespace {

struct BadState {
  std::string what;
  std::string state;
  std::string message;
};

// `item` `count` times over.
std::string repeated(const std::string& item, int count) {
  std::string text;
  text.reserve(item.size() * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    text += item;
  }
  return text;
}

// A valid QUEST part, so each case's fault is in the staircase part alone (or the other way).
const std::string kQuest = "q=quest/1;20:1;";
const std::string kStaircase = "s=staircase/1;50:1;";

const std::vector<BadState>& stateTable() {
  static const std::vector<BadState> table = {
      {"an empty cell", "", "track 's' is missing"},
      {"not <id>=<state>", "s", "'s' is not <track id>=<state>"},
      {"an unknown track", "x=staircase/1;|" + kQuest, "unknown track 'x'"},
      {"a track twice", kStaircase + "|" + kStaircase + "|" + kQuest, "track 's' appears twice"},
      {"a track missing", kStaircase, "track 'q' is missing"},
      {"a staircase state of another procedure", "s=quest/1;|" + kQuest,
       "staircase state 'quest/1;' does not start with 'staircase/1;'"},
      {"a staircase answer that is not 0 or 1", "s=staircase/1;50:yes;|" + kQuest,
       "staircase state: entry '50:yes' is not <level>:<0|1>"},
      {"a staircase level that is not a number", "s=staircase/1;fifty:1;|" + kQuest,
       "staircase state: entry 'fifty:1' is not <level>:<0|1>"},
      {"a staircase level of NaN", "s=staircase/1;nan:1;|" + kQuest,
       "staircase state: entry 'nan:1' is not <level>:<0|1>"},
      {"a staircase level beyond double's range", "s=staircase/1;1e400:1;|" + kQuest,
       "staircase state: entry '1e400:1' is not <level>:<0|1>"},
      {"a staircase entry without its answer", "s=staircase/1;50|" + kQuest,
       "staircase state: entry '50' is not terminated by ';'"},
      {"answers that do not replay to their levels",
       "s=staircase/1;" + repeated("50:1;", 41) + "|" + kQuest,
       "staircase 's' state: answer 4 was given at level 50, but replaying the answers gives 42"},
      {"a million staircase trials", "s=staircase/1;" + repeated("50:1;", 1000000) + "|" + kQuest,
       "staircase 's' state: answer 4 was given at level 50, but replaying the answers gives 42"},
      {"a QUEST level of -2", kStaircase + "|q=quest/1;-2:1;",
       "QUEST 'q' state: level -2 is not > 0"},
      {"a QUEST level of 0", kStaircase + "|q=quest/1;0:1;", "QUEST 'q' state: level 0 is not > 0"},
      {"a QUEST level of infinity", kStaircase + "|q=quest/1;inf:1;",
       "QUEST state: entry 'inf:1' is not <level>:<0|1>"},
      {"a million QUEST trials", kStaircase + "|q=quest/1;" + repeated("20:1;", 1000000),
       "QUEST 'q' state has more answers than maxTrials 40"},
      {"a NUL byte in a level", kStaircase + "|q=quest/1;2" + std::string(1, '\0') + "0:1;",
       "QUEST state: entry '2\\x000:1' is not <level>:<0|1>"},
      {"a megabyte track id", repeated("s", 1 << 20) + "=staircase/1;|" + kQuest,
       "unknown track 'ssssssssssssssssssssssssssssssssssssssssssssssssssssssssssss...' (1048576 "
       "bytes)"},
      {"a million bars", repeated("|", 1000000), "'' is not <track id>=<state>"},
  };
  return table;
}

} // namespace

TEST_CASE("the adaptive-state reader's bad-input table: one message, bounded memory and time") {
  static const depthcue::protocols::Protocol protocol = depthcue::protocols::loadProtocol(
      DEPTHCUE_SOURCE_DIR "/tests/fuzz/adaptive_state_protocol.xml");
  for (const BadState& row : stateTable()) {
    DYNAMIC_SECTION(row.what) {
      const auto outcome = depthcue::test::runCallInChild(
          [&] {
            AdaptiveTracks tracks(protocol);
            tracks.restore(row.state);
          },
          {std::chrono::seconds(20), std::size_t{512} << 20});
      CHECK_FALSE(outcome.timedOut);
      CHECK(outcome.error == row.message);
      CHECK(outcome.error.find('\n') == std::string::npos);
      CHECK(outcome.peakResidentKiB < 256 * 1024);
    }
  }
}
