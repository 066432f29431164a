#include "depthcue/gui/key_mapping.hpp"
#include "depthcue/protocols/key_names.hpp"

#include <Qt>
#include <catch2/catch.hpp>

using namespace depthcue;

TEST_CASE("every key name a protocol may use is one Qt key, and maps back to its name") {
  for (const std::string_view name : protocols::keyNames()) {
    INFO(name);
    const auto key = gui::qtKeyOf(name);
    REQUIRE(key);
    CHECK(gui::keyNameOf(*key) == std::string(name));
  }
  CHECK(gui::qtKeyOf("Left") == Qt::Key_Left);
  CHECK(gui::qtKeyOf("space") == Qt::Key_Space);
  CHECK(gui::qtKeyOf("f") == Qt::Key_F);
}

TEST_CASE("keys no protocol can name have no key name") {
  CHECK_FALSE(gui::qtKeyOf("Rigth"));
  CHECK_FALSE(gui::qtKeyOf("Escape"));
  CHECK_FALSE(gui::keyNameOf(Qt::Key_Escape));
  CHECK_FALSE(gui::keyNameOf(Qt::Key_Shift));
}
