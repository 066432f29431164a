#pragma once

// Where a photo's focus distance comes from: the text an experimenter entered, or what the
// camera wrote into the photo's EXIF block (read with nothing but the standard library; a
// reader of outside bytes, fuzzed by tests/fuzz/fuzz_photo_exif.cpp).

#include <filesystem>
#include <optional>
#include <string_view>

namespace depthcue::app {

// "600", "600 mm", "60 cm", "0.6 m" (spaces and case free) -> 600; nullopt for anything else or
// a distance <= 0.
std::optional<double> parseFocusDistanceMm(std::string_view text);

// The EXIF SubjectDistance (tag 0x9206, metres) of a JPEG or TIFF file, in mm; nullopt when
// the file has no EXIF block, no such tag, or a distance of 0 or "infinity".
std::optional<double> exifSubjectDistanceMm(const std::filesystem::path& path);

} // namespace depthcue::app
