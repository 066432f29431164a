#version 450 core
// Direct volume rendering: front-to-back emission-absorption compositing, shaded samples,
// early termination once the accumulated opacity reaches params0.y.
#include "raycast_common.glsl"
#include "raycast_classify.glsl"
#include "raycast_shading.glsl"
out vec4 fragColour;
void main() {
  Ray r;
  if (!setupRay(r)) {
    fragColour = backdrop();
    return;
  }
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
    vec3 p = r.o + r.d * (tStart + float(k) * step);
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
    prevV = v;
    havePrev = true;
    if (s.a > 0.0) {
#if RC_LIGHTING
      s.rgb = shade(s.rgb, s.a, gradientLocal(p), dirLocal);
#endif
      acc += (1.0 - acc.a) * s;
      if (acc.a >= params0.y) {
        break;
      }
    }
  }
  fragColour = acc + (1.0 - acc.a) * backdrop();
}
