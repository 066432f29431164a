// A volume header: NRRD when the input starts as one, MetaImage when its first line is a
// "key = value" line, else the study's .inf (beside an empty .raw). The header may name data
// files; the scratch folder holds none but the header itself (and the .raw), so what is
// exercised is the header's reading and its checks before any data are allocated.
#include "fuzz_support.hpp"

#include "depthcue/stimuli/volume_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  const std::string_view text = fuzz::textOf(data, size);
  std::filesystem::path file;
  if (text.starts_with("NRRD")) {
    file = fuzz::scratchFile("volume.nhdr", text);
  } else if (text.substr(0, text.find('\n')).find('=') != std::string_view::npos) {
    file = fuzz::scratchFile("volume.mhd", text);
  } else {
    fuzz::scratchFile("volume.raw", "");
    file = fuzz::scratchFile("volume.inf", text);
  }
  fuzz::refusalsAllowed([&] { (void)stimuli::loadVolumeFile(file); });
  return 0;
}
