<?xml version="1.0" encoding="UTF-8"?>
<!--
  Depth discrimination (seed study, section 5.4): two rectangles far enough apart never to
  overlap from any viewing position; the back one is d farther away and enlarged to
  b = a + a d / N so both subtend the same angle (size is no cue). The subject says which one
  (left or right) is in front; which one is in front is drawn from the trial seed. Depth
  differences decrease over the session (sequential order, levels from large to small).
  Seed result on the light field: below 5 cm hard, at 1.5 cm chance.
  The staircase variant is depth_discrimination_staircase.xml.
-->
<depthcue-protocol version="1" name="Depth discrimination">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
    <parameter name="aspect" value="1"/>
    <parameter name="frontZMm" value="0"/>
    <parameter name="marginMm" value="20"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <conditions>
    <factor name="depthMm">
      <level value="100"/>
      <level value="80"/>
      <level value="60"/>
      <level value="50"/>
      <level value="40"/>
      <level value="30"/>
      <level value="20"/>
      <level value="15"/>
      <level value="10"/>
    </factor>
  </conditions>
  <design repetitions="6" order="sequential"/>
  <practice trials="3"/>
  <screens>
    <instructions text="Two rectangles appear. Move your head if you like, then press Left or Right for the one in front."/>
    <after-practice text="Practice is over. The test starts now."/>
    <break everyTrials="18" text="Short break. Press a key to go on."/>
    <end text="Thank you."/>
  </screens>
  <exposure durationMs="4000" after="hold"/>
  <responses>
    <key response="left" key="Left"/>
    <key response="right" key="Right"/>
  </responses>
  <seed value="20060503"/>
  <model-observer display="light-field" seed="301">
    <psychometric shape="gauss" mu="25" sigma="12" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="2500" spread="0.4"/>
  </model-observer>
  <model-observer display="monitor-2d" seed="302">
    <psychometric shape="gauss" mu="1000" sigma="100" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="3000" spread="0.4"/>
  </model-observer>
  <model-observer display="stereo-monitor" seed="303">
    <psychometric shape="gauss" mu="15" sigma="8" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="2200" spread="0.4"/>
  </model-observer>
</depthcue-protocol>
