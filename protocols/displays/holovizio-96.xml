<?xml version="1.0" encoding="UTF-8"?>
<!--
  HoloVizio-style light field display of the seed study: 96 projectors of 320 x 240 behind a
  500 x 400 mm holographic screen, angular spread PHI = 0.8 deg, field of view THETA = 50 deg,
  point size on the screen s0 = 1.25 mm, fed as 6 framelets of 1280 x 1024 at 75 Hz, each
  holding 4 x 4 views of 320 x 240 under a 64-row colour-coded header.

  Coordinates (mm): screen in the plane z = 0, centred on the origin, x right, y up, viewer in
  front (z > 0), emitters behind (z < 0). With E_z < 0 the seed's ray direction
  ((S_x - E_x)/E_z, (S_y - V_y)/V_z, -1) leaves the screen point S away from the viewer, back
  along the emitter's beam horizontally, so projection and ray casting agree.

  Design viewer V: y = 0, z = 1000 mm (the viewer of the study's distortion plots).

  PROJECTOR LAYOUT. The study does not give projector positions; this layout is derived. The
  real display keeps its projectors in a compact housing and folds the outer viewing directions
  back in with side mirrors; this model has no mirrors, so the straight, wide row below stands
  in for the real projectors together with their mirror images (virtual emitters). A measured
  calibration (one <projector> per physical or virtual emitter with measured E and screen
  rectangle, plus a correction table) replaces it without any code change.
  A projector's ray through screen point S leaves it at the exit angle
  alpha = atan((S_x - E_x) / (-E_z)); an eye at Q sees S in the direction
  beta = atan((Q_x - S_x) / Q_z). Two requirements follow.
   1. Coverage: at every screen point S_x in [-L/2, L/2] (L = 500 mm) every direction within the
      field of view, |beta| <= THETA/2 = 25 deg, needs a projector, i.e. the emitters must reach
      E_x = S_x -/+ d * tan(THETA/2) at row depth d for every S_x. So the row spans
      +-(L/2 + d * tan(THETA/2)). (A row spanning only the screen width, +-250 mm at
      d = 536.1267 mm, lights only the middle ~65 % of the screen for a centred viewer at
      1000 mm: at S_x = -170 mm its largest exit angle is +8.5 deg, the eye is at +9.6 deg.)
   2. Blending: the angular pitch between neighbouring emitters seen from any screen point must
      stay below PHI = 0.8 deg. For an even row of 96 emitters seen from a point on its axis
      this is pitch / d = (L + 2 d tan(THETA/2)) / (95 d) < PHI (small angles), which needs
      d > L / (95 PHI - 2 tan(THETA/2)) = 500 / (1.32645 - 0.93262) = 1269.6 mm
      (PHI = 0.0139626 rad, tan 25 deg = 0.4663077; 1269.5 mm with the exact 2 atan(pitch / 2d)).
      Below the limit is not enough: the screen's horizontal profile is a Gaussian of full
      width at half maximum PHI (sigma = PHI / 2.3548 = 0.3397 deg), and Gaussians at pitch h
      sum to a constant only within a ripple of about 2 exp(-2 pi^2 sigma^2 / h^2): 5.7 % at
      h = PHI, 2.3 % at h = 0.713 deg (d = 2000 mm), 1.1 % at h = 0.663 deg (d = 3000 mm).
   3. Chosen: the emitters sit in one horizontal row at the height of the screen centre
      (E_y = 0) at depth d = 3000 mm (E_z = -3000 mm), far enough beyond the limit that a
      uniformly lit field looks uniform within about 1 %.
   4. Half-span 250 + 3000 * tan 25 deg = 250 + 1398.9230 = 1648.9230 mm: E_x from -1648.9230 to
      +1648.9230 mm, 96 emitters evenly spaced, pitch 3297.8459 / 95 = 34.7142 mm.
      Exit angles reached: from S_x = -250 mm, atan((-250 - 1648.923) / 3000) = -32.33 deg to
      atan((-250 + 1648.923) / 3000) = +25.00 deg; from S_x = +250 mm, -25.00 to +32.33 deg;
      from the centre, -28.79 to +28.79 deg. So +-25 deg is covered everywhere.
   5. Angular pitch: for a uniform row the largest pitch seen from S is that of the pair that
      straddles S_x, at most 2 atan(34.7142 / 2 / 3000) = 0.6630 deg. Seen from the screen
      centre (the pair at +-17.3571 mm) it is 0.6630 deg; from either edge the straddling pair
      (-260.356 and -225.642 mm for S_x = -250) gives 0.6630 deg as well, and the outermost
      pairs 0.476 deg. All below PHI = 0.8 deg, so neighbouring views blend.
   6. Every projector's image covers the whole screen (rectangle -250..250 x -200..200 mm, an
      off-axis lens shift), so every screen point receives light from all 96 emitters.
  Values are rounded to 0.1 um.
-->
<depthcue-display version="1" kind="light-field" name="HoloVizio 96 (seed study)">
  <screen widthMm="500" heightMm="400"/>
  <optics angularSpreadDeg="0.8" fieldOfViewDeg="50" pointSizeMm="1.25"/>
  <viewer yMm="0" zMm="1000"/>
  <framelets widthPx="1280" heightPx="1024" columns="4" rows="4" viewWidthPx="320" viewHeightPx="240" refreshHz="75"/>
  <projectors>
    <projector id="0" xMm="-1648.923" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="1" xMm="-1614.2088" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="2" xMm="-1579.4946" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="3" xMm="-1544.7805" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="4" xMm="-1510.0663" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="5" xMm="-1475.3521" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="6" xMm="-1440.638" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="7" xMm="-1405.9238" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="8" xMm="-1371.2096" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="9" xMm="-1336.4955" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="10" xMm="-1301.7813" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="11" xMm="-1267.0671" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="12" xMm="-1232.353" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="13" xMm="-1197.6388" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="14" xMm="-1162.9246" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="15" xMm="-1128.2105" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="16" xMm="-1093.4963" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="17" xMm="-1058.7821" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="18" xMm="-1024.068" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="19" xMm="-989.3538" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="20" xMm="-954.6396" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="21" xMm="-919.9254" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="22" xMm="-885.2113" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="23" xMm="-850.4971" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="24" xMm="-815.7829" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="25" xMm="-781.0688" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="26" xMm="-746.3546" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="27" xMm="-711.6404" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="28" xMm="-676.9263" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="29" xMm="-642.2121" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="30" xMm="-607.4979" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="31" xMm="-572.7838" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="32" xMm="-538.0696" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="33" xMm="-503.3554" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="34" xMm="-468.6413" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="35" xMm="-433.9271" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="36" xMm="-399.2129" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="37" xMm="-364.4988" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="38" xMm="-329.7846" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="39" xMm="-295.0704" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="40" xMm="-260.3563" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="41" xMm="-225.6421" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="42" xMm="-190.9279" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="43" xMm="-156.2138" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="44" xMm="-121.4996" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="45" xMm="-86.7854" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="46" xMm="-52.0713" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="47" xMm="-17.3571" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="48" xMm="17.3571" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="49" xMm="52.0713" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="50" xMm="86.7854" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="51" xMm="121.4996" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="52" xMm="156.2138" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="53" xMm="190.9279" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="54" xMm="225.6421" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="55" xMm="260.3563" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="56" xMm="295.0704" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="57" xMm="329.7846" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="58" xMm="364.4988" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="59" xMm="399.2129" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="60" xMm="433.9271" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="61" xMm="468.6413" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="62" xMm="503.3554" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="63" xMm="538.0696" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="64" xMm="572.7838" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="65" xMm="607.4979" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="66" xMm="642.2121" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="67" xMm="676.9263" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="68" xMm="711.6404" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="69" xMm="746.3546" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="70" xMm="781.0688" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="71" xMm="815.7829" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="72" xMm="850.4971" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="73" xMm="885.2113" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="74" xMm="919.9254" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="75" xMm="954.6396" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="76" xMm="989.3538" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="77" xMm="1024.068" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="78" xMm="1058.7821" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="79" xMm="1093.4963" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="80" xMm="1128.2105" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="81" xMm="1162.9246" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="82" xMm="1197.6388" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="83" xMm="1232.353" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="84" xMm="1267.0671" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="85" xMm="1301.7813" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="86" xMm="1336.4955" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="87" xMm="1371.2096" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="88" xMm="1405.9238" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="89" xMm="1440.638" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="90" xMm="1475.3521" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="91" xMm="1510.0663" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="92" xMm="1544.7805" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="93" xMm="1579.4946" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="94" xMm="1614.2088" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="95" xMm="1648.923" yMm="0" zMm="-3000" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
  </projectors>
</depthcue-display>
