#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"

#include "file_bytes.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <iterator>
#include <string>

using depthcue::parseDouble;
using depthcue::parseInteger;

TEST_CASE("user text in messages is quoted with line breaks and control bytes escaped") {
  CHECK(depthcue::quotedText("rt") == "'rt'");
  CHECK(depthcue::quotedText("1\n2") == "'1\\n2'");
  CHECK(depthcue::quotedText("a\r\nb\tc") == "'a\\r\\nb\\tc'");
  CHECK(depthcue::quotedText(std::string("x\0y\x1b\x7f", 5)) == "'x\\x00y\\x1b\\x7f'");
  CHECK(depthcue::quotedText("back\\slash") == "'back\\\\slash'");
  CHECK(depthcue::quotedText("caf\xc3\xa9") == "'caf\xc3\xa9'"); // UTF-8 kept as is
  CHECK(depthcue::escapedText("a\nb") == "a\\nb");
}

TEST_CASE("JSON strings escape quotes, backslashes and every control character") {
  CHECK(depthcue::jsonString("plain") == "\"plain\"");
  CHECK(depthcue::jsonString("say \"hi\"\\") == "\"say \\\"hi\\\"\\\\\"");
  CHECK(depthcue::jsonString("a\nb\rc\td") == "\"a\\nb\\rc\\td\"");
  CHECK(depthcue::jsonString(std::string("\0\x01\x1f", 3)) == "\"\\u0000\\u0001\\u001f\"");
  CHECK(depthcue::jsonString("\x7f\xc3\xa9") == "\"\x7f\xc3\xa9\""); // not control in JSON
}

TEST_CASE("numbers parse strictly: one optional sign and nothing around them") {
  CHECK(parseDouble("2.5") == 2.5);
  CHECK(parseDouble("+2.5") == 2.5);
  CHECK(parseDouble("-2.5e3") == -2500.0);
  CHECK(parseDouble("0.1") == 0.1);
  for (const char* bad : {"", "+", "-", "+-5", "++5", "-+5", "--5", " 1", "1 ", "1,5", "inf", "nan",
                          "-inf", "1e400", "0x10", "1e"}) {
    INFO(bad);
    CHECK_FALSE(parseDouble(bad).has_value());
  }
  CHECK(parseInteger("42") == 42);
  CHECK(parseInteger("+42") == 42);
  CHECK(parseInteger("-42") == -42);
  for (const char* bad : {"", "+", "+-5", "++5", "4.0", "1e3", "99999999999999999999"}) {
    INFO(bad);
    CHECK_FALSE(parseInteger(bad).has_value());
  }
}

using depthcue::test::readBytes;

TEST_CASE("an atomic write leaves only the final file, with exactly the new bytes") {
  depthcue::test::TempDir dir;
  const auto target = dir.path() / "out.txt";
  depthcue::writeFileAtomically(target, "a long first version");
  depthcue::writeFileAtomically(target, std::string("sh\0rt", 5));
  CHECK(readBytes(target) == std::string("sh\0rt", 5));
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()),
                      std::filesystem::directory_iterator{}) == 1);
}

TEST_CASE("an atomic write that cannot create its file names it and leaves nothing") {
  depthcue::test::TempDir dir;
  const auto target = dir.path() / "missing" / "out.txt";
  CHECK_THROWS_AS(depthcue::writeFileAtomically(target, "x"), depthcue::IoError);
  CHECK_THROWS_WITH(depthcue::writeFileAtomically(target, "x"),
                    target.string() + ": cannot write: No such file or directory");
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()),
                      std::filesystem::directory_iterator{}) == 0);
}

TEST_CASE("seeds parse over the whole 64-bit range, without a sign") {
  CHECK(depthcue::parseUnsigned("0") == 0u);
  CHECK(depthcue::parseUnsigned("+7") == 7u);
  CHECK(depthcue::parseUnsigned("18446744073709551615") == 18446744073709551615u);
  for (const char* bad : {"", "+", "-1", "+-1", "18446744073709551616", "1.0", " 1", "0x1"}) {
    INFO(bad);
    CHECK_FALSE(depthcue::parseUnsigned(bad).has_value());
  }
}
