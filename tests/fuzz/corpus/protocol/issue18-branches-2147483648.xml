<?xml version="1.0" encoding="UTF-8"?>
<!--
  Branch counting (seed study, section 5.5): 10 scenes, each of 20 branches of 1 to 5
  connected lines through random vertices in the unit cube, small cubes at the vertices, the
  target branch's first vertex marked red. The subject counts the corners of the target branch,
  without a time limit. Measures: correct count, error size |answer - truth|, time.
  Conditions (between sessions): the light field (the subject moves freely; default display)
  against the 2D monitor with mouse rotation (- -display protoco../displays/monitor-2d.xml;
  rotation "mouse" is the controller's default on a 2D monitor).
  "hold" keeps the (static) scene on screen until the answer, so the exposure only sets how
  long it is rendered before the answer is taken.
  Seed result (per session of 10 scenes): correct 7.05 vs 7.18, error size 6.15 vs 4.27,
  time 144 s vs 208 s (light field vs 2D).
-->
<depthcue-protocol version="1" name="Branch counting">
  <experiment controller="branch-counting">
    <parameter name="branches" value="2147483648"/>
    <parameter name="minLines" value="1"/>
    <parameter name="maxLines" value="5"/>
    <parameter name="minDistance" value="0.05"/>
    <parameter name="maxAttemptsPerVertex" value="100"/>
    <parameter name="cubeEdgeMm" value="200"/>
    <parameter name="vertexCubeMm" value="4"/>
    <parameter name="lineWidthMm" value="1"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <design repetitions="10" order="sequential"/>
  <screens>
    <instructions text="Count the corners of the branch that starts at the red cube, then type the number."/>
    <end text="Thank you."/>
  </screens>
  <exposure durationMs="1000" after="hold"/>
  <responses>
    <number name="corners" min="0" max="60"/>
  </responses>
  <seed value="20060505"/>
  <model-observer display="light-field" seed="501">
    <accuracy pCorrect="0.705"/>
    <reaction-time distribution="log-normal" medianMs="14400" spread="0.5"/>
    <parameter name="countErrorSd" value="1.5"/>
  </model-observer>
  <model-observer display="monitor-2d" seed="502">
    <accuracy pCorrect="0.718"/>
    <reaction-time distribution="log-normal" medianMs="20800" spread="0.5"/>
    <parameter name="countErrorSd" value="0.7"/>
  </model-observer>
  <model-observer display="stereo-monitor" seed="503">
    <accuracy pCorrect="0.72"/>
    <reaction-time distribution="log-normal" medianMs="17000" spread="0.5"/>
    <parameter name="countErrorSd" value="1"/>
  </model-observer>
</depthcue-protocol>
