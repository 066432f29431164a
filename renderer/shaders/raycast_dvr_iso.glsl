// DVR + ISO hybrid (study, figures 4.12 and 4.13): a contributing sample is moved to the iso
// crossing between it and the previous sample (or, without a crossing, to whichever of the
// two is closer to the iso value), re-classified and shaded there. RAYCAST_IF_CLAUSE = 1
// searches only where the sample exceeds the iso value and leaves the others unshaded.
// The sample lattice itself is not moved, so every ray still ends after a bounded loop.
out vec4 fragColour;
void main() {
  Ray r;
  if (!setupRay(r)) {
    fragColour = backdrop();
    return;
  }
  float iso = params0.x;
  float step = stepMm();
  float tStart = r.t0 + jitterFraction() * step;
  int n = int(ceil((r.t1 - tStart) / step));
  vec3 dirLocal = viewDirLocal(r);
  vec4 acc = vec4(0.0);
  bool havePrev = false;
  float prevV = 0.0;
  ivec3 lastCell = ivec3(-1);
  bool cellActive = true;
  int k0 = 0;
  clipToActiveBox(r, tStart, step, k0, n);
  for (int k = k0; k < n; ++k) {
    float t = tStart + float(k) * step;
    vec3 p = r.o + r.d * t;
#if RC_SKIPPING
    {
      ivec3 c = cellOf(p);
      if (c != lastCell) {
        lastCell = c;
        cellActive = texelFetch(cellTex, c, 0).b > 0.5;
      }
      if (!cellActive) {
        k = indexAfterCell(c, r, tStart, k) - 1;
        havePrev = false;
        continue;
      }
    }
#endif
    float v = sampleValue(p);
    vec4 s = classifySegment(havePrev ? prevV : v, v);
    if (s.a > 0.0) {
#if RAYCAST_IF_CLAUSE
      bool search = v > iso;
#else
      bool search = true;
#endif
      if (search) {
        float tIso = t;
        if (havePrev && (prevV - iso) * (v - iso) <= 0.0 && prevV != v) {
          tIso = refineCrossing(r, t - step, prevV, t, v);
        } else if (havePrev && abs(prevV - iso) < abs(v - iso)) {
          tIso = t - step;
        }
        vec3 pIso = r.o + r.d * tIso;
        float vIso = sampleValue(pIso);
        s = classifySegment(vIso, vIso);
#if RC_LIGHTING
        s.rgb = shade(s.rgb, s.a, gradientLocal(pIso), dirLocal);
#endif
      }
      acc += (1.0 - acc.a) * s;
      if (acc.a >= params0.y) {
        break;
      }
    }
    prevV = v;
    havePrev = true;
  }
  fragColour = acc + (1.0 - acc.a) * backdrop();
}
