#include "depthcue/renderer/framelets.hpp"
#include "image_compare.hpp"

#include <catch2/catch.hpp>

using depthcue::test::imagesMatch;
using namespace depthcue::renderer;

namespace {

// The seed display's signal: 1280 x 1024 frames of 4 x 4 views of 320 x 240 below a 64-row
// header.
FrameletLayout seedLayout() {
  return {.widthPx = 1280,
          .heightPx = 1024,
          .columns = 4,
          .rows = 4,
          .viewWidthPx = 320,
          .viewHeightPx = 240,
          .refreshHz = 75.0};
}

Image8 viewFilled(const FrameletLayout& layout, int projector) {
  Image8 view(layout.viewWidthPx, layout.viewHeightPx, 4);
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      view.at(x, y, 0) = static_cast<std::uint8_t>(projector);
      view.at(x, y, 1) = static_cast<std::uint8_t>(x);
      view.at(x, y, 2) = static_cast<std::uint8_t>(y);
      view.at(x, y, 3) = 255;
    }
  }
  return view;
}

// The views of projectors 0 to count − 1, each filled by viewFilled.
std::vector<Image8> filledViews(const FrameletLayout& layout, int count) {
  std::vector<Image8> views;
  for (int p = 0; p < count; ++p) {
    views.push_back(viewFilled(layout, p));
  }
  return views;
}

} // namespace

TEST_CASE("CRC-16/CCITT-FALSE gives the catalogued check value") {
  // The standard check: CRC of the ASCII bytes "123456789" is 0x29B1.
  const std::vector<std::uint8_t> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(crc16Ccitt(digits) == 0x29B1);
}

TEST_CASE("96 views pack into 6 framelets whose headers name their projectors") {
  const FrameletLayout layout = seedLayout();
  const std::vector<Image8> views = filledViews(layout, 96);
  const auto framelets = packFramelets(views, layout);
  REQUIRE(framelets.size() == 6);
  for (int f = 0; f < 6; ++f) {
    const FrameletHeader header =
        decodeFrameletHeader(framelets[static_cast<std::size_t>(f)], layout);
    CHECK(header.frameletIndex == f);
    CHECK(header.frameletCount == 6);
    REQUIRE(header.projectors.size() == 16);
    CHECK(header.projectors.front() == f * 16);
    CHECK(header.projectors.back() == f * 16 + 15);
  }
  // The view of projector 21 sits in framelet 1, slot 5: column 1, row 1, below the header.
  CHECK(framelets[1].at(320 + 7, 64 + 240 + 9, 0) == 21);
  CHECK(framelets[1].at(320 + 7, 64 + 240 + 9, 1) == 7);
  CHECK(framelets[1].at(320 + 7, 64 + 240 + 9, 2) == 9);
  const auto back = unpackFramelets(framelets, layout);
  REQUIRE(back.size() == 96);
  for (int p = 0; p < 96; ++p) {
    CHECK(imagesMatch(back[static_cast<std::size_t>(p)], views[static_cast<std::size_t>(p)],
                      "framelets-round-trip-view-" + std::to_string(p)));
  }
}

TEST_CASE("a partly filled last framelet lists only its used slots") {
  const FrameletLayout layout = seedLayout();
  const std::vector<Image8> views = filledViews(layout, 20);
  const auto framelets = packFramelets(views, layout);
  REQUIRE(framelets.size() == 2);
  const FrameletHeader last = decodeFrameletHeader(framelets[1], layout);
  CHECK(last.projectors == std::vector<int>{16, 17, 18, 19});
}

TEST_CASE("a damaged header is rejected with the reason") {
  const FrameletLayout layout = seedLayout();
  Image8 frame(layout.widthPx, layout.heightPx, 4);
  encodeFrameletHeader(frame, layout, FrameletHeader{2, 6, {32, 33, 34}});
  CHECK(decodeFrameletHeader(frame, layout).projectors == std::vector<int>{32, 33, 34});
  SECTION("a flipped content bit fails the CRC") {
    // Cell 10 holds bits 30-32; flip its red channel (bit 30, inside the count field).
    for (int y = 0; y < 32; ++y) {
      for (int x = 160; x < 176; ++x) {
        frame.at(x, y, 0) = static_cast<std::uint8_t>(255 - frame.at(x, y, 0));
      }
    }
    CHECK_THROWS_WITH(decodeFrameletHeader(frame, layout),
                      Catch::StartsWith("framelet header: CRC 0x"));
  }
  SECTION("a black frame has no magic") {
    Image8 black(layout.widthPx, layout.heightPx, 4);
    CHECK_THROWS_WITH(decodeFrameletHeader(black, layout),
                      "framelet header: magic 0x000 is not 0xDC3");
  }
}

TEST_CASE("the header survives a mild blur of the cell edges") {
  const FrameletLayout layout = seedLayout();
  Image8 frame(layout.widthPx, layout.heightPx, 4);
  encodeFrameletHeader(frame, layout, FrameletHeader{0, 1, {5, 6}});
  // Average each pixel with its right neighbour, as a scaler might.
  for (int y = 0; y < layout.headerHeightPx(); ++y) {
    for (int x = 0; x + 1 < layout.widthPx; ++x) {
      for (int c = 0; c < 3; ++c) {
        frame.at(x, y, c) =
            static_cast<std::uint8_t>((frame.at(x, y, c) + frame.at(x + 1, y, c)) / 2);
      }
    }
  }
  CHECK(decodeFrameletHeader(frame, layout).projectors == std::vector<int>{5, 6});
}

TEST_CASE("a layout whose views do not fit the frame is refused") {
  FrameletLayout wide = seedLayout();
  wide.columns = 5;
  CHECK_THROWS_WITH(checkFrameletLayout(wide), "framelet layout: 5x4 views of 320x240 px and a "
                                               "64-row header do not fit a 1280x1024 frame");
  // The header takes the rows above the views: five rows of views leave none for it.
  FrameletLayout tall = seedLayout();
  tall.rows = 5;
  CHECK_THROWS_WITH(checkFrameletLayout(tall),
                    "framelet layout: sizes and counts must be positive, header at least 2 rows");
}
