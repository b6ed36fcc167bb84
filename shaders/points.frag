#version 460
// Colour by distance along Out, so depth reads at a glance: near is warm and bright, far is cool
// and dim. Output is linear; the sRGB attachment encodes it.
layout(location = 0) in float depth01;
layout(location = 0) out vec4 color;

void main() {
  const vec3 nearColor = vec3(1.0, 0.45, 0.05);
  const vec3 midColor = vec3(0.75, 0.2, 0.55);
  const vec3 farColor = vec3(0.1, 0.3, 1.0);
  vec3 c = depth01 < 0.5 ? mix(nearColor, midColor, depth01 * 2.0)
                         : mix(midColor, farColor, depth01 * 2.0 - 1.0);
  color = vec4(c * (1.0 - 0.6 * depth01), 1.0);
}
