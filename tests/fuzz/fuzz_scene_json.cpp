// A scene file, as `depthcue render-scene` and `display simulate` read it.
#include "fuzz_support.hpp"

#include "depthcue/stimuli/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  const auto file = fuzz::scratchFile("scene.json", fuzz::textOf(data, size));
  fuzz::refusalsAllowed([&] { (void)stimuli::readSceneJson(file); });
  return 0;
}
