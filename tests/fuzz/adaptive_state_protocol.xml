<!-- The protocol the adaptive-state harness (fuzz_adaptive_state.cpp) restores its inputs
     into: one staircase and one QUEST track, as a resumed session's adaptive_state names them.
     The seeds in corpus/adaptive_state are cells of a session run from it. -->
<depthcue-protocol version="1" name="fuzz">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
  </experiment>
  <display file="../../protocols/displays/monitor-2d.xml"/>
  <conditions>
    <factor name="depthMm"><level value="50"/><level value="20"/></factor>
  </conditions>
  <adaptive interleave="alternate">
    <staircase id="s" parameter="depthMm" start="50" up="1" down="3" stepSizes="8 4" min="1" max="100" maxTrials="40" thresholdReversals="4" condition="depthMm=50"/>
    <quest id="q" parameter="depthMm" startLevel="20" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="40" condition="depthMm=20"/>
  </adaptive>
  <exposure durationMs="1000" after="black"/>
  <responses><key response="left" key="Left"/><key response="right" key="Right"/></responses>
  <seed value="42"/>
</depthcue-protocol>
