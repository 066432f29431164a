#version 450 core
// Iso-surface: the first crossing from below the iso value, refined by bisection between the
// last two samples, shaded with the gradient there.
#include "raycast_common.glsl"
#include "raycast_classify.glsl"
#include "raycast_shading.glsl"
#include "raycast_iso.glsl"
out vec4 fragColour;
void main() {
  Ray r;
  if (!setupRay(r)) {
    fragColour = RC_OUTPUT == 0 ? backdrop() : vec4(0.0);
    return;
  }
  float iso = params0.x;
  float step = stepMm();
  float tStart = r.t0 + jitterFraction() * step;
  int n = int(ceil((r.t1 - tStart) / step));
  bool havePrev = false;
  float prevV = 0.0;
  float tHit = -1.0;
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
    if (v >= iso) {
      if (!havePrev && k > 0) {
        // Just after a skipped cell: the lattice point before lies in it, below the iso value.
        prevV = sampleValue(r.o + r.d * (t - step));
        havePrev = prevV < iso;
      }
      tHit = havePrev ? refineCrossing(r, t - step, prevV, t, v) : t;
      break;
    }
    prevV = v;
    havePrev = true;
  }
  if (tHit < 0.0) {
    fragColour = RC_OUTPUT == 0 ? backdrop() : vec4(0.0);
    return;
  }
  vec3 pHit = r.o + r.d * tHit;
  vec3 g = gradientLocal(pHit);
#if RC_OUTPUT == 1
  fragColour = vec4(r.oWorld + r.dWorld * tHit, 1.0);
#elif RC_OUTPUT == 2
  fragColour = vec4(mat3(localToWorld) * (-normalize(g)), 1.0);
#else
#if RC_CLASS == 2
  vec3 colour = vec3(1.0);
#else
  vec3 colour = tableColour(iso).rgb;
#endif
  fragColour = vec4(shade(colour, 1.0, g, viewDirLocal(r)), 1.0);
#endif
}
