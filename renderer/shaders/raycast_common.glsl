// Specialised at compile time (VolumeRaycaster prepends the defines): llvmpipe executes both
// sides of every branch under a mask, so options are compile-time choices, not uniforms.
//   RC_CLASS 0 post / 1 pre / 2 white; RC_LIGHTING 0/1; RC_GRADIENT 0 precomputed / 1 value /
//   2 opacity; RC_SKIPPING 0/1; RC_OUTPUT 0 colour / 1 position / 2 normal; RC_JITTER 0/1;
//   RC_LOD 0 level 0 / 1 explicit level; RC_GEOMETRY 0/1 (scene geometry under the volume).
// Shared state of the volume ray caster: the parameter block (mirrored by RaycastUniforms in
// renderer/src/volume_raycaster.cpp: std140, vec4/mat4/ivec4 members only, same order), the
// textures, and the ray set-up of each display.
layout(std140, binding = 0) uniform RaycastParams {
  mat4 worldToTex;        // world mm -> volume texture coordinates, box = [0, 1]^3
  mat4 invViewProjection; // camera rays: clip -> world
  mat4 localToWorld;      // rotation of the volume's axes (normals to world)
  vec4 extentMm;          // xyz: box size in mm; w: step in mm
  vec4 viewport;          // the view in window pixels: x, y, width, height
  vec4 lfEmitter;         // light field: E (mm)
  vec4 lfViewer;          // light field: (V_y, V_z) of the design viewer
  vec4 lfRect;            // light field: (R_x-, R_x+, R_y-, R_y+) relative to (E_x, E_y)
  vec4 background;        // premultiplied, composited behind the ray's colour
  vec4 lighting;          // ambient, diffuse, specular, shininess
  vec4 params0;           // iso value, early termination opacity, step / reference length, lod
  vec4 params1;           // X-ray scale per mm, gradient weight scale per mm, jitter (0/1), -
  vec4 texelStep;         // xyz: one texel of the sampled mip level, in texture coordinates
  vec4 tableMap;          // 1D table: v * x + y; pre-integration table: v * z + w
  vec4 valueMap;          // normalised value = texel * x + y
  vec4 cellScale;         // xyz: macro cells per texture unit
  ivec4 cellDims;         // xyz: macro cells along each axis
  ivec4 flags;            // ray kind (0 camera, 1 light field), classification, skipping, gradient
  ivec4 flags2;           // output, bisection steps, lighting (0/1), -
  ivec4 noiseOffset;      // xy: this view's offset into the noise texture, z: its size - 1
  vec4 activeLo;          // box of the macro cells that can contribute, texture coordinates
  vec4 activeHi;
  vec4 mipRange;          // MIP: x floor (at or below: nothing shown), y ceiling (final once hit)
};

layout(binding = 0) uniform sampler3D volumeTex;
layout(binding = 1) uniform sampler3D gradientTex;
layout(binding = 2) uniform sampler1D tableTex;
layout(binding = 3) uniform sampler2D preintTex;
layout(binding = 4) uniform sampler3D cellTex; // r min, g max, b active (1) / skip (0)
layout(binding = 5) uniform sampler2D noiseTex;
layout(binding = 6) uniform sampler1D correctedTableTex; // premultiplied, opacity-corrected
#if RC_GEOMETRY
// The scene's geometry, drawn first for this view into textures laid out like the target (the
// fragment at window pixel (x, y) reads texel (x, y)): what the ray is composited over, and the
// window depth (glDepthRange 0..1; 1 where nothing was drawn) where the ray must stop.
layout(binding = 7) uniform sampler2D geometryColourTex; // premultiplied RGBA
layout(binding = 8) uniform sampler2D geometryDepthTex;
#endif

const int kClassPost = 0;
const int kClassPre = 1;
const int kClassWhite = 2;

struct Ray {
  vec3 o;      // origin, texture coordinates
  vec3 d;      // direction, texture units per world mm
  vec3 invD;
  vec3 oWorld; // origin and unit direction in world mm: t is a distance in mm
  vec3 dWorld;
  float t0;    // entry and exit of the box (and of the display's valid range)
  float t1;
};

// What the ray's colour is composited over: the geometry at this pixel, or the background.
vec4 backdrop() {
#if RC_GEOMETRY
  return texelFetch(geometryColourTex, ivec2(gl_FragCoord.xy), 0);
#else
  return background;
#endif
}

#if RC_GEOMETRY
// Distance (mm) from the ray's origin to the geometry drawn at this pixel; 1e30 where none.
// The geometry went through the same projection as the ray, so its depth is a point on the ray.
float geometryDistanceMm(vec2 ndc, vec3 originMm, vec3 direction) {
  float depth = texelFetch(geometryDepthTex, ivec2(gl_FragCoord.xy), 0).r;
  if (depth >= 1.0) {
    return 1e30;
  }
  float zNdc = 2.0 * depth - 1.0;
  if (flags.x == 0) {
    vec4 p = invViewProjection * vec4(ndc, zNdc, 1.0);
    return dot(p.xyz / p.w - originMm, direction);
  }
  // Light field: projectLightField() gives NDC z = -z / V_z, and the ray leaves the screen
  // plane z = 0, where its origin lies.
  return -lfViewer.y * zNdc / direction.z;
}
#endif

// The ray through this fragment, clipped to the box (and to the geometry in front of its far
// end). False when it misses.
bool setupRay(out Ray r) {
  vec2 ndc = (gl_FragCoord.xy - viewport.xy) / viewport.zw * 2.0 - 1.0;
  float tMin;
  float tMax;
  if (flags.x == 0) {
    vec4 n = invViewProjection * vec4(ndc, -1.0, 1.0);
    vec4 f = invViewProjection * vec4(ndc, 1.0, 1.0);
    r.oWorld = n.xyz / n.w;
    vec3 farPoint = f.xyz / f.w;
    r.dWorld = normalize(farPoint - r.oWorld);
    tMin = 0.0;
    tMax = length(farPoint - r.oWorld);
  } else {
    // Mirror of screenPointFromNdc() and lightFieldRay() (light_field_projection.hpp).
    vec4 q = lfRect;
    vec3 e = lfEmitter.xyz;
    float relX = 0.5 * (ndc.x * (q.y - q.x) + (q.y + q.x));
    float relY = 0.5 * (ndc.y * (q.w - q.z) + (q.w + q.z));
    vec2 s = vec2(relX + e.x, relY + e.y);
    r.oWorld = vec3(s, 0.0);
    r.dWorld = normalize(vec3((s.x - e.x) / e.z, (s.y - lfViewer.x) / lfViewer.y, -1.0));
    // Projectable points lie between the design viewer plane and the emitter plane.
    tMin = lfViewer.y / r.dWorld.z;
    tMax = e.z / r.dWorld.z;
  }
#if RC_GEOMETRY
  tMax = min(tMax, geometryDistanceMm(ndc, r.oWorld, r.dWorld));
#endif
  r.o = (worldToTex * vec4(r.oWorld, 1.0)).xyz;
  r.d = mat3(worldToTex) * r.dWorld;
  vec3 safeD = mix(r.d, vec3(1e-20), lessThan(abs(r.d), vec3(1e-20)));
  r.invD = 1.0 / safeD;
  vec3 ta = -r.o * r.invD;
  vec3 tb = (vec3(1.0) - r.o) * r.invD;
  vec3 lo = min(ta, tb);
  vec3 hi = max(ta, tb);
  r.t0 = max(max(lo.x, lo.y), max(lo.z, tMin));
  r.t1 = min(min(hi.x, hi.y), min(hi.z, tMax));
  return r.t1 > r.t0;
}

float stepMm() { return extentMm.w; }
float lod() { return params0.w; }

// texture() at level 0: on llvmpipe the explicit-lod path is about twice as slow, and the
// textures have a single level unless a coarser one is selected (VolumeTexture::selectLevel).
float sampleValue(vec3 p) {
#if RC_LOD
  float texel = textureLod(volumeTex, p, lod()).r;
#else
  float texel = texture(volumeTex, p).r;
#endif
  return texel * valueMap.x + valueMap.y;
}

// Start offset in [0, 1) steps: the view's window of the seeded noise texture (0 when off).
float jitterFraction() {
#if RC_JITTER
  ivec2 px = (ivec2(gl_FragCoord.xy - viewport.xy) + noiseOffset.xy) & noiseOffset.z;
  return texelFetch(noiseTex, px, 0).r;
#else
  return 0.0;
#endif
}

// Macro cell of a texture position, and the ray parameter where the ray leaves that cell.
ivec3 cellOf(vec3 p) { return clamp(ivec3(p * cellScale.xyz), ivec3(0), cellDims.xyz - 1); }
float cellExit(ivec3 c, Ray r) {
  vec3 lo = vec3(c) / cellScale.xyz;
  vec3 hi = vec3(c + 1) / cellScale.xyz;
  vec3 t = max((lo - r.o) * r.invD, (hi - r.o) * r.invD);
  return min(t.x, min(t.y, t.z));
}
// The first lattice index k (t = tStart + k step) at or beyond the cell's exit.
int indexAfterCell(ivec3 c, Ray r, float tStart, int k) {
  return max(k + 1, int(ceil((cellExit(c, r) - tStart) / stepMm())));
}

// Narrows the lattice indices [k0, n) to the samples near the box of active macro cells. The
// lattice stays anchored at the volume box's entry (no sample moves); one index of margin at
// each end leaves the samples on the box's faces to the per-cell test.
void clipToActiveBox(Ray r, float tStart, float step, inout int k0, inout int n) {
#if RC_SKIPPING
  vec3 ta = (activeLo.xyz - r.o) * r.invD;
  vec3 tb = (activeHi.xyz - r.o) * r.invD;
  vec3 lo = min(ta, tb);
  vec3 hi = max(ta, tb);
  float t0 = max(max(lo.x, lo.y), lo.z);
  float t1 = min(min(hi.x, hi.y), hi.z);
  if (t1 < t0) {
    n = k0;
    return;
  }
  k0 = max(k0, int(floor((t0 - tStart) / step)));
  n = min(n, int(ceil((t1 - tStart) / step)) + 1);
#endif
}
