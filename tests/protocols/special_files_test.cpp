#include "child_process.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/protocols/protocol.hpp"
#include "depthcue/protocols/transfer_function_xml.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <sys/stat.h>

using namespace depthcue::protocols;
using depthcue::test::errorInChild;
using depthcue::test::TempDir;

// A FIFO blocked the reader forever and /dev/zero fed it until memory ran out; each reader
// runs in a child that is killed after 2 s, so a regression fails instead of hanging.
TEST_CASE("a protocol or display file that is a FIFO or a device is refused at once") {
  TempDir dir("special-files");
  const std::string fifo = (dir.path() / "protocol.xml").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string notRegular = fifo + ": not a regular file (a FIFO)";
  CHECK(errorInChild([&] { loadProtocol(fifo); }) == notRegular);
  CHECK(errorInChild([&] { loadDisplay(fifo); }) == notRegular);
  CHECK(errorInChild([&] { loadTransferFunction(fifo); }) == notRegular);
  CHECK(errorInChild([&] { loadProtocol("/dev/zero"); }) ==
        "/dev/zero: not a regular file (a character device)");
}
