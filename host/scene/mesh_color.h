// `lookout render --color` on a mesh file's meshes (scene/color_mode.h is the points'): the
// colour goes into each vertex's w (scene/meshes.h) before the meshes are uploaded.
//   file        the file's vertex or material colours (the default where the file has them)
//   solid:r,g,b one colour
//   height      the points' height ramp along World Up, 1st to 99th percentile of the vertices
// With no --color and no file colours the palette stays. depth, intensity and class are refused:
// a mesh is shaded and faded with distance already, and has no intensity or class.
#pragma once

#include "scene/color_mode.h"
#include "scene/meshes.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>

namespace lookout::scene {

// Colours the meshes of `objects` whose id is at least `firstMesh` (a file's, after the
// library's own). `fileColors`: whether the file gave colours. Returns the kind applied (Auto
// resolved: File, or Depth for "the palette stayed"). Throws std::invalid_argument "--color
// MODE: reason" for a mode a mesh cannot take.
ColorKind applyMeshColorMode(MeshLibrary& meshes, const ObjectField& objects, uint32_t firstMesh,
                             bool fileColors, const ColorMode& mode, const glm::dvec3& worldUp,
                             const std::string& name);

}  // namespace lookout::scene
