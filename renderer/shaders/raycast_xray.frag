#version 450 core
// X-ray: the weighted sum of the colour along the ray (order independent). Emission without
// absorption: it adds to what lies behind (the background, or the scene's geometry).
#include "raycast_common.glsl"
#include "raycast_classify.glsl"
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
  vec3 sum = vec3(0.0);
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
        continue;
      }
    }
#endif
    float v = sampleValue(p);
#if RC_CLASS == 2
    sum += vec3(v);
#else
    vec4 c = tableColour(v);
    sum += c.rgb * c.a;
#endif
  }
  fragColour = vec4(backdrop().rgb + sum * step * params1.x, 1.0);
}
