<?xml version="1.0" encoding="UTF-8"?>
<!--
  Focus squares (seed study, section 5.3): three wireframe squares at different depths and
  sizes, in three collections across the screen, photographed with a single-lens camera at
  several focus settings. There is no subject answer: the session renders and saves the scene
  images for each setting and records the camera focus setting the experimenter enters.
  The levels of "focusSetting" label the photographs (near the front square, on the screen,
  at the back square).
  For `depthcue analyze focus-stack`: frame all four corner markers (filled squares on the
  screen plane, markerSizeMm) in every photo, name the photo of trial N trial_NNN*.jpg (or
  .png, .tif), and enter the focus distance with its unit ("0.6 m", "60 cm", "600 mm");
  a JPEG's EXIF SubjectDistance is used instead where the camera wrote one.
-->
<depthcue-protocol version="1" name="Focus squares">
  <experiment controller="focus-squares">
    <parameter name="depthsMm" value="-60 0 60"/>
    <parameter name="sizesMm" value="30 60 90"/>
    <parameter name="collectionXMm" value="-150 0 150"/>
    <parameter name="collectionYMm" value="0"/>
    <parameter name="lineWidthMm" value="1"/>
    <parameter name="markerSizeMm" value="20"/>
  </experiment>
  <display file="../displays/holovizio-96.xml"/>
  <conditions>
    <factor name="focusSetting">
      <level value="near"/>
      <level value="screen"/>
      <level value="far"/>
    </factor>
  </conditions>
  <design repetitions="1" order="sequential"/>
  <screens>
    <instructions text="Set the camera focus for each setting, take the photograph, then enter the focus distance."/>
  </screens>
  <exposure durationMs="1000" after="hold"/>
  <seed value="20060502"/>
</depthcue-protocol>
