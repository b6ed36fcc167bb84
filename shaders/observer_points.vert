#version 460
// The observer's view of every input point (world space), coloured by what the MAIN camera's
// cull decides for it: classify() from cull_classify.glsl, the same code and the same float
// arithmetic as cull_points.comp, on the main camera's CullParams. So the picture shows exactly
// what the cull removed (the article's "An Optimization", Figure 9: P behind the camera).
#include "shared.h"

layout(push_constant) uniform Draw { ObserverDrawParams draw; };
layout(std140, binding = kBindingCullParams) uniform Params { CullParams params; };

#include "cull_classify.glsl"

layout(location = 0) in vec4 worldPos;
layout(location = 0) out vec3 color;

void main() {
  const uint why = classify(worldPos, loadView());
  if (why == kRemovedNonFinite) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // z < 0: outside the clip volume, never drawn
    color = vec3(0.0);
  } else {
    gl_Position = draw.viewProjection * vec4(worldPos.xyz, 1.0);
    color = why == kKept ? vec3(1.0, 0.42, 0.04)      // kept: warm
            : why == kRemovedBehind ? vec3(0.015, 0.07, 0.55)  // behind: blue, seen on the ground
                                    : vec3(0.2, 0.05, 0.25);  // beyond far / outside a side: purple
  }
  gl_PointSize = draw.pointSize;
}
