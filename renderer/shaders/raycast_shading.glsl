// Gradients (precomputed, or central differences in the shader of the value or of the
// classified opacity) and Blinn-Phong lighting with a headlight, in the volume's local mm axes.
vec3 gradientLocal(vec3 p) {
#if RC_GRADIENT == 0
#if RC_LOD
  return textureLod(gradientTex, p, lod()).xyz;
#else
  return texture(gradientTex, p).xyz;
#endif
#else
  vec3 h = texelStep.xyz;
  vec3 twoSpacingMm = 2.0 * extentMm.xyz * h;
#if RC_GRADIENT == 1
  vec3 a = vec3(sampleValue(p + vec3(h.x, 0, 0)), sampleValue(p + vec3(0, h.y, 0)),
                sampleValue(p + vec3(0, 0, h.z)));
  vec3 b = vec3(sampleValue(p - vec3(h.x, 0, 0)), sampleValue(p - vec3(0, h.y, 0)),
                sampleValue(p - vec3(0, 0, h.z)));
#else
  vec3 a = vec3(classifiedOpacity(sampleValue(p + vec3(h.x, 0, 0))),
                classifiedOpacity(sampleValue(p + vec3(0, h.y, 0))),
                classifiedOpacity(sampleValue(p + vec3(0, 0, h.z))));
  vec3 b = vec3(classifiedOpacity(sampleValue(p - vec3(h.x, 0, 0))),
                classifiedOpacity(sampleValue(p - vec3(0, h.y, 0))),
                classifiedOpacity(sampleValue(p - vec3(0, 0, h.z))));
#endif
  return (a - b) / twoSpacingMm;
#endif
}

// The ray's direction in local mm axes (texture units scaled by the box size).
vec3 viewDirLocal(Ray r) { return normalize(r.d * extentMm.xyz); }

// Lit premultiplied colour: colour (ka + kd N.L) + ks (N.H)^n alpha, with L = H = towards the
// eye (headlight) and a two-sided normal; blended with the unlit colour by the gradient
// magnitude weight when that is on. A zero gradient leaves the colour unlit.
vec3 shade(vec3 colour, float alpha, vec3 g, vec3 dirLocal) {
  float magnitude = length(g);
  if (RC_LIGHTING == 0 || magnitude < 1e-12) {
    return colour;
  }
  vec3 n = -g / magnitude;
  vec3 v = -dirLocal;
  if (dot(n, v) < 0.0) {
    n = -n;
  }
  float nDotL = max(dot(n, v), 0.0);
  vec3 lit = colour * (lighting.x + lighting.y * nDotL) + lighting.z * pow(nDotL, lighting.w) * alpha;
  float w = params1.y > 0.0 ? clamp(magnitude * params1.y, 0.0, 1.0) : 1.0;
  return mix(colour, lit, w);
}
