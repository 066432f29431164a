// A results CSV, as `depthcue analyze` and --resume read it.
#include "fuzz_support.hpp"

#include "depthcue/results/csv_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace depthcue;
  fuzz::refusalsAllowed(
      [&] { (void)results::parseCsv(std::string(fuzz::textOf(data, size)), "fuzz.csv"); });
  return 0;
}
