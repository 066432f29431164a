<?xml version="1.0" encoding="UTF-8"?>
<!--
  Depth discrimination, adaptive: the task of depth_discrimination.xml with the depth
  difference d driven by two interleaved 1-up-3-down staircases (one from far above the
  expected threshold, one from below it), which converge on the 79.4 % correct point
  (Levitt 1971). Each stops after 12 reversals or 60 trials; its threshold is the mean of the
  last 8 reversal levels. Steps shrink from 16 to 2 mm over the first reversals.
-->
<depthcue-protocol version="1" name="Depth discrimination, staircase">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
    <parameter name="aspect" value="1"/>
    <parameter name="frontZMm" value="0"/>
    <parameter name="marginMm" value="20"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <adaptive interleave="random">
    <staircase id="from-above" parameter="depthMm" start="100" up="1" down="3" stepSizes="16 8 4 2" min="2" max="150" stopReversals="12" maxTrials="60" thresholdReversals="8"/>
    <staircase id="from-below" parameter="depthMm" start="10" up="1" down="3" stepSizes="16 8 4 2" min="2" max="150" stopReversals="12" maxTrials="60" thresholdReversals="8"/>
  </adaptive>
  <practice trials="3" level="100"/>
  <screens>
    <instructions text="Two rectangles appear. Move your head if you like, then press Left or Right for the one in front."/>
    <break everyTrials="40" text="Short break. Press Space to go on."/>
    <end text="Thank you."/>
  </screens>
  <exposure durationMs="4000" after="hold"/>
  <responses>
    <key response="left" key="Left"/>
    <key response="right" key="Right"/>
  </responses>
  <seed value="20060504"/>
  <model-observer display="light-field" seed="401">
    <psychometric shape="gauss" mu="25" sigma="12" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="2500" spread="0.4"/>
  </model-observer>
  <model-observer display="monitor-2d" seed="402">
    <psychometric shape="gauss" mu="1000" sigma="100" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="3000" spread="0.4"/>
  </model-observer>
  <model-observer display="stereo-monitor" seed="403">
    <psychometric shape="gauss" mu="15" sigma="8" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="2200" spread="0.4"/>
  </model-observer>
</depthcue-protocol>
