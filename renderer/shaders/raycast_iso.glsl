// Iso-value crossing between two samples that bracket it: bisection, then one secant step.
float refineCrossing(Ray r, float ta, float va, float tb, float vb) {
  float iso = params0.x;
  for (int i = 0; i < flags2.y; ++i) {
    float tm = 0.5 * (ta + tb);
    float vm = sampleValue(r.o + r.d * tm);
    if ((vm - iso) * (va - iso) <= 0.0) {
      tb = tm;
      vb = vm;
    } else {
      ta = tm;
      va = vm;
    }
  }
  return vb != va ? ta + (tb - ta) * clamp((iso - va) / (vb - va), 0.0, 1.0) : 0.5 * (ta + tb);
}
