// A display description, as every protocol and `depthcue display` read it.
#include "fuzz_support.hpp"

#include "depthcue/protocols/display_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  fuzz::refusalsAllowed([&] {
    (void)protocols::parseDisplay(std::string(fuzz::textOf(data, size)), "fuzz.xml",
                                  DEPTHCUE_BUNDLED_DISPLAYS);
  });
  return 0;
}
