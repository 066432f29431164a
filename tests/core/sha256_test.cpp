#include "depthcue/core/sha256.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

using namespace depthcue;

// Test vectors of FIPS 180-2, appendix B.
TEST_CASE("SHA-256 of 'abc' matches FIPS 180-2 B.1") {
  CHECK(sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_CASE("SHA-256 of the 448-bit two-block message matches FIPS 180-2 B.2") {
  CHECK(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST_CASE("SHA-256 of one million 'a' matches FIPS 180-2 B.3, fed whole or in pieces") {
  const std::string million(1000000, 'a');
  const std::string expected = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";
  CHECK(sha256Hex(million) == expected);
  Sha256 pieces;
  for (std::size_t i = 0; i < million.size(); i += 997) {
    pieces.update(std::string_view(million).substr(i, 997));
  }
  CHECK(pieces.hexDigest() == expected);
}

TEST_CASE("SHA-256 of the empty input and of a file") {
  CHECK(sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const depthcue::test::TempDir dir("sha256");
  const std::filesystem::path path = dir.write("depthcue_sha256_test.txt", "abc");
  CHECK(sha256FileHex(path) == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(sha256FileHex(path),
                    path.string() + ": cannot open: No such file or directory");
}
