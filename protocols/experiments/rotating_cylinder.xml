<?xml version="1.0" encoding="UTF-8"?>
<!--
  Rotating cylinder (seed study, section 5.2): a cylinder of Perlin noise rendered depth-
  obliviously (X-ray or MIP, colour = white x value) rotates about its own axis for 1 s, left or
  right at random (drawn from the trial seed), always at the same speed; then the screen goes
  black and the subject says which way it turned. 20 trials per rendering mode; the order of
  the two modes is counterbalanced over subjects (Williams square by subject number).
  Run it on each display: the light field (default), the 2D monitor with orthographic
  projection (- -display protocols/displays/monitor-2d-orthographic.xml) and the stereo monitor.
  Seed result: 2D about 56 % correct (chance), light field about 87 %, stereo like the light field.
-->
<depthcue-protocol version="1" name="Rotating cylinder">
  <experiment controller="rotating-cylinder">
    <parameter name="volumeSize" value="64"/>
    <parameter name="radius" value="0.4"/>
    <parameter name="height" value="0.8"/>
    <parameter name="noiseFrequency" value="8"/>
    <parameter name="contrast" value="1"/>
    <parameter name="edgeMm" value="100"/>
    <parameter name="speedDegPerS" value="90"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <conditions>
    <factor name="rendering">
      <level value="xray"/>
      <level value="mip"/>
    </factor>
  </conditions>
  <design repetitions="20" order="latin-square"/>
  <practice trials="2"/>
  <screens>
    <instructions text="A cylinder will turn for one second. Press Left or Right for the way its front moved."/>
    <after-practice text="Practice is over. The test starts now."/>
    <break betweenBlocks="true" text="Short break. Press a key to go on."/>
    <end text="Thank you."/>
  </screens>
  <exposure durationMs="1000" after="black"/>
  <responses>
    <key response="left" key="Left"/>
    <key response="right" key="Right"/>
  </responses>
  <seed value="20060501"/>
  <model-observer display="light-field" seed="101">
    <accuracy pCorrect="0.87"/>
    <reaction-time distribution="log-normal" medianMs="900" spread="0.35"/>
  </model-observer>
  <model-observer display="monitor-2d" seed="102">
    <accuracy pCorrect="0.56"/>
    <reaction-time distribution="log-normal" medianMs="1100" spread="0.4"/>
  </model-observer>
  <model-observer display="stereo-monitor" seed="103">
    <accuracy pCorrect="0.87"/>
    <reaction-time distribution="log-normal" medianMs="900" spread="0.35"/>
  </model-observer>
</depthcue-protocol>
