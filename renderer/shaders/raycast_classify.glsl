// Classification: post-classified 1D table (opacity-corrected for the step), pre-integrated
// 2D table (built for the step), or white x value without a transfer function.
vec4 tableColour(float v) { return texture(tableTex, v * tableMap.x + tableMap.y); }

float correctedOpacity(float alpha) { return 1.0 - pow(max(1.0 - alpha, 0.0), params0.z); }

// Premultiplied colour and opacity of one step around value v.
vec4 classifyPost(float v) {
#if RC_CLASS == 2
  float a = correctedOpacity(clamp(v, 0.0, 1.0));
  return vec4(vec3(a), a);
#else
  return texture(correctedTableTex, v * tableMap.x + tableMap.y);
#endif
}

// The segment from value vf (front) to vb (back), one step long.
vec4 classifySegment(float vf, float vb) {
#if RC_CLASS == 1
  return texture(preintTex, vec2(vf, vb) * tableMap.z + tableMap.w);
#else
  return classifyPost(vb);
#endif
}

// Unit-step opacity of value v, for gradients of the classified opacity.
float classifiedOpacity(float v) {
#if RC_CLASS == 2
  return clamp(v, 0.0, 1.0);
#else
  return tableColour(v).a;
#endif
}
