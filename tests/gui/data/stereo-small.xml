<?xml version="1.0" encoding="UTF-8"?>
<!-- The small test monitor as a red-cyan anaglyph stereo display ([gui] tests). -->
<depthcue-display version="1" kind="stereo-monitor" name="small test anaglyph">
  <screen widthMm="132.84" heightMm="74.72" widthPx="320" heightPx="180" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
  <stereo eyeSeparationMm="63" output="anaglyph-red-cyan"/>
</depthcue-display>
