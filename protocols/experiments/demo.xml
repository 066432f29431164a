<?xml version="1.0" encoding="UTF-8"?>
<!--
  The demo (depthcue demo): the depth-discrimination task, short, for model subjects on the
  light field and the 2D monitor. Four depth differences x 6 repetitions, shuffled; a 50 ms
  exposure is 1 frame on the light field (12.5 3D frames per second) and 3 frames at 60 Hz,
  so a session renders little. The model observers follow the seed study's result: on the
  light field depth is seen from motion parallax (50 % + half of Phi((d - 25 mm) / 12 mm)),
  on the 2D monitor it is not (chance). A stereo monitor (binocular disparity) is modelled
  too, for running this protocol on ../displays/stereo-monitor.xml with depthcue run.
-->
<depthcue-protocol version="1" name="Demo: depth discrimination">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
    <parameter name="aspect" value="1"/>
    <parameter name="frontZMm" value="0"/>
    <parameter name="marginMm" value="20"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <conditions>
    <factor name="depthMm">
      <level value="80"/>
      <level value="40"/>
      <level value="20"/>
      <level value="10"/>
    </factor>
  </conditions>
  <design repetitions="6" order="shuffled"/>
  <screens continueKey="Space">
    <instructions text="Two rectangles appear for a moment. Press the Left arrow if the left one is in front, the Right arrow if the right one is. Guess when unsure."/>
    <end text="Thank you: the session is complete."/>
  </screens>
  <exposure durationMs="50" after="black"/>
  <responses>
    <key response="left" key="Left"/>
    <key response="right" key="Right"/>
  </responses>
  <seed value="7"/>
  <model-observer display="light-field" seed="1">
    <psychometric shape="gauss" mu="25" sigma="12" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="1500" spread="0.35"/>
  </model-observer>
  <model-observer display="stereo-monitor" seed="3">
    <psychometric shape="gauss" mu="15" sigma="8" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="1400" spread="0.35"/>
  </model-observer>
  <model-observer display="monitor-2d" seed="2">
    <psychometric shape="gauss" mu="1000" sigma="100" guess="0.5" lapse="0.02"/>
    <reaction-time distribution="log-normal" medianMs="1800" spread="0.35"/>
  </model-observer>
</depthcue-protocol>
