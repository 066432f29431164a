#include "depthcue/gui/response_collector.hpp"

#include <catch2/catch.hpp>

using namespace depthcue;
using gui::EntryKind;
using gui::ResponseCollector;

namespace {

protocols::ResponseMapping leftRight() {
  protocols::ResponseMapping r;
  r.keys = {{"left", "Left"}, {"right", "Right"}};
  return r;
}

} // namespace

TEST_CASE("a key answer's reaction time runs from the first flip to the press") {
  const auto responses = leftRight();
  ResponseCollector c(responses, EntryKind::Keys);
  c.beginTrial();
  c.stimulusOnset(100.250);
  CHECK_FALSE(c.keyPressed("Up", false, 100.3)); // not a response key
  const auto answer = c.keyPressed("Right", false, 100.7355);
  REQUIRE(answer);
  CHECK(answer->response == "right");
  CHECK(*answer->reactionTimeMs == Approx(485.5).margin(1e-9));
  CHECK(*answer->responseS == 100.7355);
  CHECK(*answer->earlyResponses == 0);
}

TEST_CASE("response keys before the first flip do not answer and are counted") {
  const auto responses = leftRight();
  ResponseCollector c(responses, EntryKind::Keys);
  c.beginTrial();
  CHECK_FALSE(c.keyPressed("Left", false, 10.0));
  c.keyReleased("Left", false);
  CHECK_FALSE(c.keyPressed("Right", false, 10.1));
  c.keyReleased("Right", false);
  CHECK_FALSE(c.keyPressed("Space", false, 10.15)); // not a response: not counted
  c.stimulusOnset(10.2);
  const auto answer = c.keyPressed("Left", false, 10.9);
  REQUIRE(answer);
  CHECK(*answer->earlyResponses == 2);
  c.keyReleased("Left", false);
  // A new trial starts the count again.
  c.beginTrial();
  c.stimulusOnset(20.0);
  CHECK(*c.keyPressed("Left", false, 20.5)->earlyResponses == 0);
}

TEST_CASE("auto-repeat and keys held since before the stimulus never answer") {
  const auto responses = leftRight();
  ResponseCollector c(responses, EntryKind::Keys);
  c.beginTrial();
  CHECK_FALSE(c.keyPressed("Left", false, 1.0)); // held down from here
  c.stimulusOnset(1.5);
  CHECK_FALSE(c.keyPressed("Left", true, 1.6));  // its auto-repeat
  CHECK_FALSE(c.keyPressed("Right", true, 1.7)); // repeat without a press: ignored too
  c.keyReleased("Left", false);
  const auto answer = c.keyPressed("Left", false, 2.0); // a fresh press answers
  REQUIRE(answer);
  CHECK(*answer->reactionTimeMs == Approx(500.0));
}

TEST_CASE("a number is typed as digits, corrected with Backspace and submitted with Enter") {
  protocols::ResponseMapping responses;
  responses.number = protocols::NumberResponse{"corners", 0, 60};
  ResponseCollector c(responses, EntryKind::Number);
  c.beginTrial();
  c.stimulusOnset(5.0);
  CHECK_FALSE(c.keyPressed("Return", false, 5.1));
  CHECK(c.entryProblem() == "type a number first");
  CHECK_FALSE(c.keyPressed("7", false, 5.2));
  CHECK_FALSE(c.keyPressed("9", false, 5.3));
  CHECK(c.typed() == "79");
  CHECK_FALSE(c.keyPressed("Enter", false, 5.4)); // 79 > 60
  CHECK(c.entryProblem() == "answer with a number from 0 to 60");
  CHECK_FALSE(c.keyPressed("Backspace", false, 5.5));
  CHECK(c.typed() == "7");
  CHECK(c.entryProblem().empty());
  const auto answer = c.keyPressed("Enter", false, 6.25);
  REQUIRE(answer);
  CHECK(answer->response == "7");
  CHECK(*answer->reactionTimeMs == Approx(1250.0));
}

TEST_CASE("the experimenter's focus setting accepts a decimal number") {
  const protocols::ResponseMapping none;
  ResponseCollector c(none, EntryKind::Text);
  c.beginTrial();
  c.stimulusOnset(0.0);
  for (const char* k : {"1", "2", ".", "5"}) {
    CHECK_FALSE(c.keyPressed(k, false, 0.1));
  }
  const auto answer = c.keyPressed("Return", false, 3.0);
  REQUIRE(answer);
  CHECK(answer->response == "12.5");
}

TEST_CASE("a press delivered after the first flip but stamped before it is early, not an answer") {
  const auto responses = leftRight();
  ResponseCollector c(responses, EntryKind::Keys);
  c.beginTrial();
  c.stimulusOnset(10.0);
  // Pressed while the first frame was drawn; the event loop delivers it after the flip.
  CHECK_FALSE(c.keyPressed("Left", false, 9.95));
  CHECK_FALSE(c.keyPressed("Left", true, 10.2)); // its repeat
  c.keyReleased("Left", false);
  const auto answer = c.keyPressed("Left", false, 10.5);
  REQUIRE(answer);
  CHECK(*answer->earlyResponses == 1);
  CHECK(*answer->reactionTimeMs == Approx(500.0));
}
