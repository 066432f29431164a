#pragma once

// Small display files for GL tests that must stay fast on llvmpipe.

namespace depthcue::test {

// Three small projectors behind a 200 x 150 mm screen, framelets of two 128 x 96 views (two
// framelets: views 0-1, then view 2).
inline constexpr const char* kSmallLightFieldXml =
    R"(<depthcue-display version="1" kind="light-field" name="lf">
  <screen widthMm="200" heightMm="150"/>
  <optics angularSpreadDeg="0.8" fieldOfViewDeg="50" pointSizeMm="1.25"/>
  <viewer yMm="0" zMm="1000"/>
  <framelets widthPx="256" heightPx="112" columns="2" rows="1" viewWidthPx="128" viewHeightPx="96" refreshHz="75"/>
  <projectors>
    <projector id="0" xMm="-300" yMm="0" zMm="-1500" leftMm="-100" rightMm="100" bottomMm="-75" topMm="75" widthPx="128" heightPx="96"/>
    <projector id="1" xMm="0" yMm="0" zMm="-1500" leftMm="-100" rightMm="100" bottomMm="-75" topMm="75" widthPx="128" heightPx="96"/>
    <projector id="2" xMm="300" yMm="0" zMm="-1500" leftMm="-100" rightMm="100" bottomMm="-75" topMm="75" widthPx="128" heightPx="96"/>
  </projectors>
</depthcue-display>)";

} // namespace depthcue::test
