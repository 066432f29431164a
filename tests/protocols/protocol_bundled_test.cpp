#include "depthcue/protocols/protocol.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

using namespace depthcue::protocols;

namespace {

const std::filesystem::path kExperiments =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols" / "experiments";

} // namespace

TEST_CASE("Every bundled protocol loads and validates") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExperiments)) {
    if (entry.path().extension() == ".xml") {
      INFO(entry.path().string());
      CHECK_NOTHROW(loadProtocol(entry.path()));
      ++count;
    }
  }
  CHECK(count == 7);
}

TEST_CASE("The bundled rotating cylinder protocol follows the study's design") {
  const Protocol p = loadProtocol(kExperiments / "rotating_cylinder.xml");
  CHECK(p.controller() == "rotating-cylinder");
  CHECK(p.design()->repetitions == 20);
  CHECK(p.exposure().durationMs == 1000);
  CHECK(p.exposure().after == AfterExposure::Black);
  REQUIRE(p.factors().size() == 1);
  CHECK(p.factors()[0].levels == std::vector<std::string>{"xray", "mip"});
  CHECK(p.display().kind() == DisplayKind::LightField);
  CHECK(std::get<ModelAccuracy>(p.modelObserver(DisplayKind::Monitor2d)->answer).pCorrect == 0.56);
  CHECK(std::get<ModelAccuracy>(p.modelObserver(DisplayKind::LightField)->answer).pCorrect == 0.87);
}

TEST_CASE("The bundled depth discrimination protocols decrease the depth or adapt it") {
  const Protocol fixed = loadProtocol(kExperiments / "depth_discrimination.xml");
  CHECK(fixed.design()->order == TrialOrder::Sequential);
  const auto& levels = fixed.factors().at(0).levels;
  for (std::size_t i = 1; i < levels.size(); ++i) {
    CHECK(std::stod(levels[i]) < std::stod(levels[i - 1]));
  }
  const Protocol adaptive = loadProtocol(kExperiments / "depth_discrimination_staircase.xml");
  REQUIRE(adaptive.adaptive());
  CHECK(adaptive.adaptive()->tracks.size() == 2);
  for (const AdaptiveTrack& t : adaptive.adaptive()->tracks) {
    CHECK(t.parameter() == "depthMm");
    const auto& s = std::get<StaircaseDefinition>(t.procedure);
    CHECK(s.up == 1);
    CHECK(s.down == 3);
  }
}

TEST_CASE("The bundled branch counting protocol shows 10 scenes and asks for a count") {
  const Protocol p = loadProtocol(kExperiments / "branch_counting.xml");
  CHECK(p.design()->repetitions == 10);
  CHECK(p.conditions().size() == 1);
  REQUIRE(p.responses().number.has_value());
  CHECK(p.parameter("branches")->value == "20");
  CHECK(p.parameter("maxLines")->value == "5");
}

TEST_CASE("The demo protocol has model observers for the light field and the 2D monitor") {
  const Protocol p = loadProtocol(kExperiments / "demo.xml");
  CHECK(p.modelObserver(DisplayKind::LightField) != nullptr);
  CHECK(p.modelObserver(DisplayKind::Monitor2d) != nullptr);
  CHECK(p.design()->repetitions * p.conditions().size() <= 40);
}

TEST_CASE("Every bundled protocol validates against protocol.xsd when xmllint is installed") {
  if (!std::filesystem::exists("/usr/bin/xmllint")) {
    WARN("xmllint not installed: schema check skipped");
    return;
  }
  const auto schema =
      std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols" / "schema" / "protocol.xsd";
  for (const auto& entry : std::filesystem::directory_iterator(kExperiments)) {
    if (entry.path().extension() == ".xml") {
      INFO(entry.path().string());
      const std::string command = "/usr/bin/xmllint --noout --schema '" + schema.string() + "' '" +
                                  entry.path().string() + "' 2>/dev/null";
      CHECK(std::system(command.c_str()) == 0);
    }
  }
}
