<?xml version="1.0" encoding="UTF-8"?>
<!--
  A 24-inch 16:9 LCD monitor, 1920 x 1080 at 60 Hz, viewed from 600 mm in front of the screen
  centre. Visible image area 531.36 x 298.89 mm (24 in = 609.6 mm diagonal at 16:9), so
  pixels are 0.27675 mm square.
  projection="perspective" gives correct angular sizes at the viewing distance; the rotating
  cylinder experiment uses projection="orthographic" (this file).
-->
<depthcue-display version="1" kind="monitor-2d" name="24-inch monitor, orthographic">
  <screen widthMm="531.36" heightMm="298.89" widthPx="1920" heightPx="1080" refreshHz="60"/>
  <viewing distanceMm="600" projection="orthographic"/>
</depthcue-display>
