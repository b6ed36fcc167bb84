#version 460
// The main camera's Out vector, axes, cull plane and frustum as world-space lines, seen by the
// observer. Each vertex is vec4(world xyz, kObserverLine* colour).
#include "shared.h"

layout(push_constant) uniform Draw { ObserverDrawParams draw; };

layout(location = 0) in vec4 vertex;
layout(location = 0) out vec3 color;

void main() {
  gl_Position = draw.viewProjection * vec4(vertex.xyz, 1.0);
  // Instance i moves the line by (i & 1, i >> 1) pixels (scaled by w: the offset is in NDC).
  const vec2 shift = vec2(float(gl_InstanceIndex & 1), float(gl_InstanceIndex >> 1));
  gl_Position.xy += shift * vec2(draw.pixelX, draw.pixelY) * gl_Position.w;
  const uint kind = uint(vertex.w) & (kObserverLineDim - 1u);
  const vec3 c = kind == kObserverLineOut       ? vec3(0.3, 1.0, 0.15)
                 : kind == kObserverLineFrustum ? vec3(0.9, 0.9, 0.9)
                 : kind == kObserverLineRight   ? vec3(1.0, 0.15, 0.15)
                 : kind == kObserverLineUp      ? vec3(0.2, 0.9, 1.0)
                 : kind == kObserverLinePlane   ? vec3(0.3, 0.55, 1.0)
                 : kind == kObserverLineWorld   ? vec3(0.32, 0.32, 0.32)
                 : kind == kObserverLineText    ? vec3(0.95, 0.95, 0.95)
                 : kind == kObserverLineKept    ? vec3(1.0, 0.42, 0.04)
                 : kind == kObserverLineCulled  ? vec3(0.45, 0.35, 1.0)
                                                : vec3(1.0, 0.85, 0.1);
  color = (uint(vertex.w) & kObserverLineDim) != 0u ? 0.25 * c : c;
}
