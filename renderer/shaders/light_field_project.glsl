// GLSL mirror of depthcue::renderer::projectLightField() (light_field_projection.hpp): same
// formulas, same order of operations. Change both or neither; tests hold them together.
uniform vec3 emitterMm;     // E
uniform vec2 viewerYZMm;    // (V_y, V_z) of the design viewer
uniform vec4 rectRelativeMm; // (R_x−, R_x+, R_y−, R_y+) relative to (E_x, E_y)

// Returns (ndc_x, ndc_y, depth H_z).
vec3 projectLightField(vec3 p) {
  vec3 e = emitterMm;
  float vy = viewerYZMm.x;
  float vz = viewerYZMm.y;
  vec4 r = rectRelativeMm;
  float xs = e.x - e.z * (e.x - p.x) / (e.z - p.z);
  float ys = vy - vz * (vy - p.y) / (vz - p.z);
  float relX = xs - e.x;
  float relY = ys - e.y;
  return vec3((2.0 * relX - (r.y + r.x)) / (r.y - r.x), (2.0 * relY - (r.w + r.z)) / (r.w - r.z),
              -p.z / vz);
}
