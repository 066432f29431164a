#pragma once

// The focus distance a camera wrote into a photo's EXIF block, read with nothing but the
// standard library (a reader of outside bytes: tests/fuzz/fuzz_photo_exif.cpp fuzzes it).

#include <filesystem>
#include <optional>

namespace depthcue::app {

// The EXIF SubjectDistance (tag 0x9206, metres) of a JPEG or TIFF file, in mm; nullopt when
// the file has no EXIF block, no such tag, or a distance of 0 or "infinity".
std::optional<double> exifSubjectDistanceMm(const std::filesystem::path& path);

} // namespace depthcue::app
