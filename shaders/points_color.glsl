// The points' colour by distance along Out, one definition for both rasterizers: near is warm
// and bright, far is cool and dim, so depth reads at a glance. Linear; srgb.glsl encodes it.
float depth01Of(float viewZ, vec4 depthRange) {
  return clamp((viewZ - depthRange.x) / (depthRange.y - depthRange.x), 0.0, 1.0);
}

vec4 pointColor(float depth01) {
  const vec3 nearColor = vec3(1.0, 0.45, 0.05);
  const vec3 midColor = vec3(0.75, 0.2, 0.55);
  const vec3 farColor = vec3(0.1, 0.3, 1.0);
  vec3 c = depth01 < 0.5 ? mix(nearColor, midColor, depth01 * 2.0)
                         : mix(midColor, farColor, depth01 * 2.0 - 1.0);
  return vec4(c * (1.0 - 0.6 * depth01), 1.0);
}
