// The other embedded point scenes of `lookout render --scene NAME` (the lattice is in
// default_scene.h), and the choice by name. Deterministic like the lattice: the same options give
// the same points everywhere.
#pragma once

#include "scene/default_scene.h"

#include <optional>
#include <string>

namespace lookout::scene {

struct GroundGridOptions {
  float height = -2.0f;         // the plane y = height, below the article's eye
  float extent = 30.0f;         // lines from -extent to +extent in x and z
  float spacing = 1.0f;         // one line every `spacing` units
  uint32_t pointsPerUnit = 40;  // along each line
};
// Grid lines of points on a ground plane: with the camera looking level, depth and the cull read
// at a glance (the grid behind the eye is exactly what is culled).
PointScene makeGroundGrid(const GroundGridOptions& options = {});

struct PointCloudOptions {
  uint64_t count = 1000000;
  float radius = 20.0f;
  uint32_t seed = 7;
};
// `count` points in a ball around the origin, denser towards the centre: a generic cloud for
// timing frames of a given size.
PointScene makePointCloud(const PointCloudOptions& options = {});

// "lattice", "grid", "cloud" or "cloud:N" (N points); nullopt for any other name ("default",
// with its meshes, is an object scene: makeNamedObjectScene in object_scenes.h). Throws
// std::invalid_argument for a malformed N.
std::optional<PointScene> makeNamedScene(const std::string& name);
// The names makeNamedScene knows, for --help and errors.
const char* sceneNames();

}  // namespace lookout::scene
