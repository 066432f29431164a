<?xml version="1.0" encoding="UTF-8"?>
<!-- A small 2D monitor for the [gui] tests: 320 x 180 px, so llvmpipe draws it quickly. -->
<depthcue-display version="1" kind="monitor-2d" name="small test monitor">
  <screen widthMm="132.84" heightMm="74.72" widthPx="320" heightPx="180" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
</depthcue-display>
