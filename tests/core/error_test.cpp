#include "depthcue/core/error.hpp"
#include "depthcue/core/text.hpp"
#include "message_of.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

using depthcue::Error;
using depthcue::InputError;
using depthcue::SourceLocation;

TEST_CASE("an error's one-line form is context, location, field and message") {
  CHECK(std::string(Error("plain").what()) == "plain");
  CHECK(std::string(Error("required", SourceLocation{"p.xml", 12, 5, "element <a> attribute 'x'"})
                        .what()) == "p.xml:12:5: element <a> attribute 'x': required");
  CHECK(std::string(Error("not a number", SourceLocation{"a.csv", 4, 0, "column 'rt'"}).what()) ==
        "a.csv:4: column 'rt': not a number");
  CHECK(std::string(Error("cannot open", SourceLocation{"a.csv", 0, 0, ""}).what()) ==
        "a.csv: cannot open");
  CHECK(std::string(Error("bad", SourceLocation{"", 0, 0, "key 'sizes'"}).what()) ==
        "key 'sizes': bad");

  InputError e("too small", SourceLocation{"d.xml", 3, 1, ""});
  e.withContext("display").withContext("reading protocol p.xml");
  CHECK(std::string(e.what()) == "reading protocol p.xml: display: d.xml:3:1: too small");
  CHECK(e.message() == "too small");
  CHECK(e.context() == std::vector<std::string>{"reading protocol p.xml", "display"});
  REQUIRE(e.location().has_value());
  CHECK(e.location()->line == 3);
}

TEST_CASE("a location is added where the thrower could not know it, and never replaced") {
  InputError e("must be > 0");
  e.withLocation(SourceLocation{"a.csv", 7, 0, "column 'x'"});
  CHECK(std::string(e.what()) == "a.csv:7: column 'x': must be > 0");
  e.withLocation(SourceLocation{"b.csv", 1, 0, ""});
  CHECK(std::string(e.what()) == "a.csv:7: column 'x': must be > 0");
}

TEST_CASE("context added to a caught error keeps its type when rethrown") {
  CHECK(depthcue::test::messageOf<depthcue::IoError>([] {
          try {
            throw depthcue::IoError("cannot open", SourceLocation{"v.nrrd", 0, 0, ""});
          } catch (Error& e) {
            e.withContext("loading volume");
            throw;
          }
        }) == "loading volume: v.nrrd: cannot open");
}

TEST_CASE("a call in the wrong state names the call and the reason") {
  CHECK(depthcue::test::messageOf<depthcue::StateError>([] {
          depthcue::requireState(false, "Controller::stimulus", "called before configure()");
        }) == "Controller::stimulus: called before configure()");
  CHECK_NOTHROW(depthcue::requireState(true, "x", "y"));
}

TEST_CASE("trim and split use ASCII white space only") {
  CHECK(depthcue::trimmed("  a b\t\r\n") == "a b");
  CHECK(depthcue::trimmed(" \t ").empty());
  CHECK(depthcue::splitWords(" 1  2\t3\n") == std::vector<std::string_view>{"1", "2", "3"});
  CHECK(depthcue::splitWords("   ").empty());
  CHECK(depthcue::splitWords("caf\xc3\xa9 x") == std::vector<std::string_view>{"caf\xc3\xa9", "x"});
  CHECK(depthcue::splitAt("a,,b", ',') == std::vector<std::string_view>{"a", "", "b"});
  CHECK(depthcue::splitAt("", ',') == std::vector<std::string_view>{""});
  CHECK(depthcue::asciiLowercase("RaW Ab9") == "raw ab9");
}
