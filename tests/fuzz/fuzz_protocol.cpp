// A protocol as `depthcue validate` reads it: parsed against the bundled displays, its
// controller configured, and subject 1's trial plan derived.
#include "fuzz_support.hpp"

#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  fuzz::refusalsAllowed([&] {
    const protocols::Protocol protocol = protocols::parseProtocol(
        std::string(fuzz::textOf(data, size)), "fuzz.xml", DEPTHCUE_BUNDLED_PROTOCOLS);
    const auto controller = experiments::configuredController(protocol);
    (void)experiments::planTrials(protocol, 1);
  });
  return 0;
}
