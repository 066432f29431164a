<?xml version="1.0" encoding="UTF-8"?>
<!--
  The same 24-inch 1920 x 1080 monitor as monitor-2d.xml, viewed from 600 mm, driven as a
  stereo display: red-cyan anaglyph with glasses, eyes 63 mm apart (a typical adult
  interpupillary distance; also the schema default when eyeSeparationMm is left out).
  The screen plane is the zero-parallax plane.
-->
<depthcue-display version="1" kind="stereo-monitor" name="24-inch monitor, red-cyan anaglyph">
  <screen widthMm="531.36" heightMm="298.89" widthPx="1920" heightPx="1080" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
  <stereo eyeSeparationMm="63" output="anaglyph-red-cyan"/>
</depthcue-display>
