// The EXIF block of a photo, as `depthcue analyze focus-stack` reads its focus distance: the
// bytes as a JPEG and as a TIFF.
#include "fuzz_support.hpp"

#include "focus_distance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  const std::string_view bytes = fuzz::textOf(data, size);
  fuzz::refusalsAllowed(
      [&] { (void)app::exifSubjectDistanceMm(fuzz::scratchFile("p.jpg", bytes)); });
  fuzz::refusalsAllowed(
      [&] { (void)app::exifSubjectDistanceMm(fuzz::scratchFile("p.tif", bytes)); });
  return 0;
}
