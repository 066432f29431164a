#include "depthcue/protocols/transfer_function_xml.hpp"
#include "depthcue/protocols/xml_error.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>

using namespace depthcue;
using namespace depthcue::protocols;

namespace {

std::string wrap(const std::string& points) {
  return "<depthcue-transfer-function version=\"1\" name=\"t\">\n" + points +
         "</depthcue-transfer-function>\n";
}

} // namespace

TEST_CASE("a transfer function file round-trips exactly through save and load") {
  TransferFunctionFile f;
  f.name = "bone & \"skin\"";
  f.points = {
      {0.0, 0.0, 0.0, 0.0, 0.0}, {0.1 + 0.2, 1.0 / 3.0, 0.5, 0.25, 0.125}, {1.0, 1, 1, 1, 1}};
  const depthcue::test::TempDir dir("tf");
  saveTransferFunction(dir / "roundtrip.xml", f);
  const TransferFunctionFile back = loadTransferFunction(dir / "roundtrip.xml");
  CHECK(back.name == f.name);
  REQUIRE(back.points.size() == 3);
  CHECK(back.points[1].value == 0.1 + 0.2); // bit-exact, not approximately
  CHECK(back.points[1].r == 1.0 / 3.0);
  CHECK(back.points[2].a == 1.0);
}

TEST_CASE("transfer function files report problems with line and column") {
  CHECK_THROWS_WITH(
      parseTransferFunction(wrap("  <point value=\"0.5\" r=\"1\" g=\"1\" b=\"1\"/>\n"), "tf.xml"),
      "tf.xml:2:3: element <point> attribute 'a': required");
  CHECK_THROWS_WITH(
      parseTransferFunction(wrap("  <point value=\"0.5\" r=\"1\" g=\"1\" b=\"1\" a=\"1\"/>\n"
                                 "  <point value=\"0.4\" r=\"1\" g=\"1\" b=\"1\" a=\"1\"/>\n"),
                            "tf.xml"),
      "tf.xml:3:10: element <point> attribute 'value': 0.4 must be greater than the previous "
      "point's 0.5");
  CHECK_THROWS_WITH(parseTransferFunction(wrap(""), "tf.xml"),
                    "tf.xml:1:1: element <depthcue-transfer-function>: at least one <point> is "
                    "required");
  CHECK_THROWS_WITH(
      parseTransferFunction("<depthcue-transfer-function version=\"2\"/>", "tf.xml"),
      "tf.xml:1:29: element <depthcue-transfer-function> attribute 'version': unsupported "
      "version 2 (this build reads version 1)");
  CHECK_THROWS_AS(loadTransferFunction("/nonexistent/tf.xml"), IoError);
}

TEST_CASE("transfer function channels outside [0, 1] are rejected") {
  CHECK_THROWS_AS(
      parseTransferFunction(wrap("  <point value=\"0.5\" r=\"1.5\" g=\"1\" b=\"1\" a=\"1\"/>\n"),
                            "tf.xml"),
      XmlError);
}
