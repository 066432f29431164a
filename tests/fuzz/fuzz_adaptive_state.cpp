// An adaptive_state cell, as --resume restores a staircase and a QUEST track from it.
#include "fuzz_support.hpp"

#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/protocols/protocol.hpp"

#ifndef DEPTHCUE_BUNDLED_PROTOCOLS
#error "DEPTHCUE_BUNDLED_PROTOCOLS names protocols/experiments"
#endif

namespace {

// One staircase and one QUEST track over the same parameter.
const char* const kProtocol = R"(<depthcue-protocol version="1" name="fuzz">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
  </experiment>
  <display file="../displays/monitor-2d.xml"/>
  <conditions>
    <factor name="depthMm"><level value="50"/><level value="20"/></factor>
  </conditions>
  <adaptive interleave="alternate">
    <staircase id="s" parameter="depthMm" start="50" up="1" down="3" stepSizes="8 4" min="1" max="100" maxTrials="40" thresholdReversals="4" condition="depthMm=50"/>
    <quest id="q" parameter="depthMm" startLevel="20" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="40" condition="depthMm=20"/>
  </adaptive>
  <exposure durationMs="1000" after="black"/>
  <responses><key response="left" key="Left"/><key response="right" key="Right"/></responses>
  <seed value="42"/>
</depthcue-protocol>
)";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  static const protocols::Protocol protocol =
      protocols::parseProtocol(kProtocol, "fuzz.xml", DEPTHCUE_BUNDLED_PROTOCOLS);
  experiments::AdaptiveTracks tracks(protocol);
  fuzz::refusalsAllowed([&] { tracks.restore(fuzz::textOf(data, size)); });
  return 0;
}
