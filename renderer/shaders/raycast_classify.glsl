// Classification: post-classified 1D table (opacity-corrected for the step), pre-integrated
// 2D table (built for the step), or white x value without a transfer function.
vec4 tableColour(float v) { return texture(tableTex, v * tableMap.x + tableMap.y); }

float correctedOpacity(float alpha) { return 1.0 - pow(max(1.0 - alpha, 0.0), params0.z); }

// Premultiplied colour and opacity of one step around value v.
vec4 classifyPost(float v) {
  if (flags.y == kClassWhite) {
    float a = correctedOpacity(clamp(v, 0.0, 1.0));
    return vec4(vec3(a), a);
  }
  return texture(correctedTableTex, v * tableMap.x + tableMap.y);
}

// The segment from value vf (front) to vb (back), one step long.
vec4 classifySegment(float vf, float vb) {
  if (flags.y == kClassPre) {
    return texture(preintTex, vec2(vf, vb) * tableMap.z + tableMap.w);
  }
  return classifyPost(vb);
}

// Unit-step opacity of value v, for gradients of the classified opacity.
float classifiedOpacity(float v) {
  return flags.y == kClassWhite ? clamp(v, 0.0, 1.0) : tableColour(v).a;
}
