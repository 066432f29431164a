#version 450 core
// Maximum intensity projection; the transfer function (or white x value) is applied to the
// maximum. With skipping, a macro-cell traversal: the running maximum starts at the floor
// (values the transfer function shows as nothing), a cell whose maximum cannot raise it is
// left at its exit (checked again after every sample, so the rest of a cell goes once the
// maximum reaches the cell's), and the ray stops once nothing can change the pixel.
// Every sample taken lies on the same lattice as without skipping: the image is the same.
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
#if RC_SKIPPING
  float floorV = mipRange.x;
  float vMax = floorV;
  int k = 0;
  clipToActiveBox(r, tStart, step, k, n);
  float cellMax = 0.0;
  float tCellExit = -1e30; // the first sample looks its cell up
  while (k < n) {
    float t = tStart + float(k) * step;
    if (t >= tCellExit) {
      ivec3 c = cellOf(r.o + r.d * t);
      cellMax = texelFetch(cellTex, c, 0).g;
      tCellExit = cellExit(c, r);
    }
    if (cellMax <= vMax) {
      k = max(k + 1, int(ceil((tCellExit - tStart) / step)));
      continue;
    }
    vMax = max(vMax, sampleValue(r.o + r.d * t));
    if (vMax >= mipRange.y) {
      break;
    }
    ++k;
  }
  if (vMax <= floorV) {
    fragColour = backdrop();
    return;
  }
#else
  float vMax = -1.0;
  for (int k = 0; k < n; ++k) {
    vMax = max(vMax, sampleValue(r.o + r.d * (tStart + float(k) * step)));
  }
  if (vMax < 0.0) {
    fragColour = backdrop();
    return;
  }
#endif
#if RC_CLASS == 2 && RC_GEOMETRY
  // White x value over geometry: the value is the opacity too (as in DVR's white class), or
  // the box's empty parts would cover the geometry behind them in black.
  vec4 c = vec4(vec3(vMax), clamp(vMax, 0.0, 1.0));
#elif RC_CLASS == 2
  vec4 c = vec4(vec3(vMax), 1.0);
#else
  vec4 t = tableColour(vMax);
  vec4 c = vec4(t.rgb * t.a, t.a);
#endif
  fragColour = c + (1.0 - c.a) * backdrop();
}
