#include "file_bytes.hpp"
#include "temp_files.hpp"

#include "focus_distance.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <string>

using depthcue::app::exifSubjectDistanceMm;
using depthcue::app::parseFocusDistanceMm;

namespace {

// A TIFF block: IFD0 with the Exif IFD pointer (offset 26), the Exif IFD with one entry of
// SubjectDistance (offset 44 for the value), in either byte order.
std::string tiffBlock(bool little, std::uint32_t numerator, std::uint32_t denominator,
                      std::uint16_t type = 5) {
  std::string t;
  const auto u16 = [&](unsigned v) {
    const char lo = static_cast<char>(v & 0xFF), hi = static_cast<char>((v >> 8) & 0xFF);
    t += little ? std::string{lo, hi} : std::string{hi, lo};
  };
  const auto u32 = [&](std::uint32_t v) {
    if (little) {
      u16(v & 0xFFFF);
      u16(v >> 16);
    } else {
      u16(v >> 16);
      u16(v & 0xFFFF);
    }
  };
  t += little ? "II" : "MM";
  u16(42);
  u32(8);
  u16(1);
  u16(0x8769);
  u16(4);
  u32(1);
  u32(26);
  u32(0);
  u16(1);
  u16(0x9206);
  u16(type);
  u32(1);
  u32(44);
  u32(0);
  u32(numerator);
  u32(denominator);
  return t;
}

std::string jpegWith(const std::string& tiff) {
  const std::string body = std::string("Exif\0\0", 6) + tiff;
  const std::size_t length = body.size() + 2;
  return std::string("\xFF\xD8", 2) + std::string("\xFF\xE1", 2) + static_cast<char>(length >> 8) +
         static_cast<char>(length & 0xFF) + body + std::string("\xFF\xDA\x00\x02", 4) +
         std::string(8, '\0');
}

std::optional<double> exifOf(const std::string& bytes, const std::string& name) {
  const depthcue::test::TempDir dir("exif");
  depthcue::test::writeBytes(dir.path() / name, bytes);
  return exifSubjectDistanceMm(dir.path() / name);
}

} // namespace

TEST_CASE("a focus distance is read in mm, cm or m") {
  CHECK(parseFocusDistanceMm("600") == 600.0);
  CHECK(parseFocusDistanceMm("600 mm") == 600.0);
  CHECK(parseFocusDistanceMm(" 60 cm ") == 600.0);
  CHECK(parseFocusDistanceMm("0.6 m") == 600.0);
  CHECK(parseFocusDistanceMm("1.2M") == 1200.0);
  CHECK_FALSE(parseFocusDistanceMm("near"));
  CHECK_FALSE(parseFocusDistanceMm("600 km"));
  CHECK_FALSE(parseFocusDistanceMm("m"));
  CHECK_FALSE(parseFocusDistanceMm("-5 cm"));
  CHECK_FALSE(parseFocusDistanceMm("0"));
  CHECK_FALSE(parseFocusDistanceMm(""));
}

TEST_CASE("the EXIF subject distance of a JPEG and a TIFF, in either byte order") {
  CHECK(exifOf(jpegWith(tiffBlock(true, 95, 100)), "a.jpg") == Approx(950.0));
  CHECK(exifOf(jpegWith(tiffBlock(false, 6, 5)), "b.JPEG") == Approx(1200.0));
  CHECK(exifOf(tiffBlock(false, 3, 4), "c.tif") == Approx(750.0));
  // Fill bytes before a marker are allowed (JPEG B.1.1.2).
  std::string padded = jpegWith(tiffBlock(true, 1, 2));
  padded.insert(2, "\xFF\xFF", 2);
  CHECK(exifOf(padded, "d.jpg") == Approx(500.0));
}

TEST_CASE("an EXIF block without a usable distance gives none, and never reads past its end") {
  CHECK_FALSE(exifOf(jpegWith(tiffBlock(true, 0, 1)), "zero.jpg"));          // unknown
  CHECK_FALSE(exifOf(jpegWith(tiffBlock(true, 0xFFFFFFFFu, 1)), "inf.jpg")); // infinity
  CHECK_FALSE(exifOf(jpegWith(tiffBlock(true, 5, 0)), "div.jpg"));           // no denominator
  CHECK_FALSE(exifOf(jpegWith(tiffBlock(true, 5, 1, 3)), "short.jpg"));      // a SHORT
  const std::string whole = jpegWith(tiffBlock(true, 95, 100));
  // Cut anywhere inside the EXIF segment (it ends where the scan's marker starts).
  const std::size_t segmentEnd = whole.find("\xFF\xDA");
  for (std::size_t cut = 0; cut < segmentEnd; cut += 3) {
    INFO("cut at " << cut);
    CHECK_FALSE(exifOf(whole.substr(0, cut), "cut.jpg"));
  }
  CHECK(exifOf(whole.substr(0, segmentEnd), "whole-segment.jpg") == Approx(950.0));
  CHECK_FALSE(exifOf("not a jpeg at all", "x.jpg"));
  CHECK_FALSE(exifOf(jpegWith(tiffBlock(true, 95, 100)), "x.png")); // PNG: no EXIF read
}
