<?xml version="1.0" encoding="UTF-8"?>
<!-- The small test monitor with quad-buffered stereo ([gui] tests). -->
<depthcue-display version="1" kind="stereo-monitor" name="small test quad-buffered">
  <screen widthMm="132.84" heightMm="74.72" widthPx="320" heightPx="180" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
  <stereo eyeSeparationMm="63" output="quad-buffered"/>
</depthcue-display>
