#pragma once

// Builds protocols from inline XML for the experiments tests; the display files are the
// bundled ones.

#include "depthcue/protocols/protocol.hpp"

#include <filesystem>
#include <string>

namespace depthcue::test {

inline const std::filesystem::path kDisplayDir =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols" / "displays";

// A protocol around `body` (conditions, design or adaptive, practice, screens) on the 60 Hz
// 2D monitor, exposure 1000 ms, seed 42.
inline protocols::Protocol protocolWith(const std::string& body,
                                        const std::string& display = "monitor-2d.xml") {
  const std::string xml = R"(<depthcue-protocol version="1" name="test">
  <experiment controller="depth-discrimination"/>
  <display file=")" + display +
                          R"("/>
)" + body + R"(
  <exposure durationMs="1000" after="black"/>
  <seed value="42"/>
</depthcue-protocol>
)";
  return protocols::parseProtocol(xml, "test.xml", kDisplayDir);
}

} // namespace depthcue::test
