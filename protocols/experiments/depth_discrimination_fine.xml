<?xml version="1.0" encoding="UTF-8"?>
<!--
  Depth discrimination at small depth differences, for the image-computable observer
  (run with observer image; experiments/include/depthcue/experiments/image_observer.hpp).
  The study's task (depth_discrimination.xml: two size-compensated rectangles, which one is in
  front, 4 s looking time) at the depths where a stereoacuity-limited observer's threshold
  lies: 0.5 to 12 mm instead of the study's 10 to 100 mm, which such an observer gets right
  every time on the light field. Shuffled, 8 repetitions of 8 levels.
  The image observer: disparity noise 30 arcsec (human stereoacuity), eyes 65 mm apart at the
  design viewer, head still. For motion parallax set headSpeedMmPerS (mm/s, sideways; the head
  passes the design viewer half-way through the exposure). It has no model observer: its
  answers are what the image observer predicts, on any display given with display FILE.
-->
<depthcue-protocol version="1" name="Depth discrimination, small depths">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
    <parameter name="aspect" value="1"/>
    <parameter name="frontZMm" value="0"/>
    <parameter name="marginMm" value="20"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <conditions>
    <factor name="depthMm">
      <level value="0.5"/>
      <level value="1"/>
      <level value="2"/>
      <level value="3"/>
      <level value="4"/>
      <level value="6"/>
      <level value="8"/>
      <level value="12"/>
    </factor>
  </conditions>
  <design repetitions="8" order="shuffled"/>
  <practice trials="3"/>
  <screens>
    <instructions text="Two rectangles appear. Move your head if you like, then press Left or Right for the one in front."/>
    <after-practice text="Practice is over. The test starts now."/>
    <break everyTrials="32" text="Short break. Press a key to go on."/>
    <end text="Thank you."/>
  </screens>
  <exposure durationMs="4000" after="hold"/>
  <responses>
    <key response="left" key="Left"/>
    <key response="right" key="Right"/>
  </responses>
  <seed value="20060504"/>
  <image-observer seed="312" disparityNoiseArcsec="30" speedWeberFraction="0.07" eyeSeparationMm="65" headSpeedMmPerS="0"/>
</depthcue-protocol>
