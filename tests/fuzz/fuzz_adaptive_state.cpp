// An adaptive_state cell, as --resume restores a staircase and a QUEST track from it.
#include "fuzz_support.hpp"

#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/protocols/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  // One staircase and one QUEST track over the same parameter.
  static const protocols::Protocol protocol = protocols::loadProtocol(DEPTHCUE_FUZZ_PROTOCOL);
  experiments::AdaptiveTracks tracks(protocol);
  fuzz::refusalsAllowed([&] { tracks.restore(fuzz::textOf(data, size)); });
  return 0;
}
