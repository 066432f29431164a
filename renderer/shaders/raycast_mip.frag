#version 450 core
// Maximum intensity projection; the transfer function (or white x value) is applied to the
// maximum. Macro cells whose maximum cannot raise the current one are skipped.
#include "raycast_common.glsl"
#include "raycast_classify.glsl"
out vec4 fragColour;
void main() {
  Ray r;
  if (!setupRay(r)) {
    fragColour = background;
    return;
  }
  float step = stepMm();
  float tStart = r.t0 + jitterFraction() * step;
  int n = int(ceil((r.t1 - tStart) / step));
  float vMax = -1.0;
  ivec3 lastCell = ivec3(-1);
  for (int k = 0; k < n; ++k) {
    vec3 p = r.o + r.d * (tStart + float(k) * step);
    if (flags.z != 0) {
      ivec3 c = cellOf(p);
      if (c != lastCell) {
        lastCell = c;
        if (texelFetch(cellTex, c, 0).g <= vMax) {
          k = indexAfterCell(c, r, tStart, k) - 1;
          continue;
        }
      }
    }
    vMax = max(vMax, sampleValue(p));
  }
  if (vMax < 0.0) {
    fragColour = background;
    return;
  }
  vec4 c;
  if (flags.y == kClassWhite) {
    c = vec4(vec3(vMax), 1.0);
  } else {
    vec4 t = tableColour(vMax);
    c = vec4(t.rgb * t.a, t.a);
  }
  fragColour = c + (1.0 - c.a) * background;
}
