// Linear to sRGB (IEC 61966-2-1), the one encoder of every shader that writes a target: targets
// are UNORM and each writer encodes, so both rasterizers' colours come out of this function and
// a colour already in sRGB (a file's) is written as it is stored. Host mirror: vk/srgb.h.
vec4 encodeSrgb(vec4 linear) {
  const vec3 c = clamp(linear.rgb, 0.0, 1.0);
  const vec3 curve = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return vec4(mix(c * 12.92, curve, greaterThan(c, vec3(0.0031308))), linear.a);
}
