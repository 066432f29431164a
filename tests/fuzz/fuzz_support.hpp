#pragma once

// Shared by the libFuzzer harnesses: what counts as the reader refusing an input (an
// InputError, or an IoError for a file it names that is not there), and a scratch folder for
// readers that take a path. Any other exception escapes the harness, so libFuzzer reports it
// as a crash with the input that caused it: std::bad_alloc, std::out_of_range, a StateError
// or a library's own exception type are all findings.

#include "depthcue/core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

// Where the bundled protocols and displays are (tests/fuzz/CMakeLists.txt defines both): a
// protocol's display file and a display's correction tables are relative to them.
#if !defined(DEPTHCUE_BUNDLED_PROTOCOLS) || !defined(DEPTHCUE_BUNDLED_DISPLAYS)
#error "DEPTHCUE_BUNDLED_PROTOCOLS and DEPTHCUE_BUNDLED_DISPLAYS must name the bundled folders"
#endif

namespace depthcue::fuzz {

inline std::string_view textOf(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read`, accepting the refusals a reader is allowed to give.
template <typename Read>
void refusalsAllowed(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const IoError&) {
  }
}

// A folder of this process's own under the system's temporary folder, made once.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    const auto path =
        std::filesystem::temp_directory_path() / ("depthcue-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return folder;
}

// Writes `bytes` to `name` in the scratch folder (replacing the last input's) and returns it.
inline std::filesystem::path scratchFile(const std::string& name, std::string_view bytes) {
  const auto path = scratchFolder() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

} // namespace depthcue::fuzz
