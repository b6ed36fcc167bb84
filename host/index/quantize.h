// The position quantization of an index: Potree stores int32 × scale + offset. A LAS keeps its
// own scale and offset, so its points are exact; any other file gets a power of ten chosen from
// its extent (the finest that keeps the extent within 2^30 steps), so a point moves by at most
// half a step per axis (docs/conventions.md, "Indexes").
#pragma once

#include "index/octree.h"
#include "scene/point_reader.h"

#include <optional>

namespace lookout::index {

// `tight` holds every point; lasScale/lasOffset are a LAS header's (nullopt for other files).
Quantization chooseQuantization(const scene::Bounds& tight,
                                const std::optional<glm::dvec3>& lasScale,
                                const std::optional<glm::dvec3>& lasOffset);

// The root's cube: starts at the points' minimum, its side the largest extent plus one step, so
// every point lies inside it and below its maximum.
Box rootCube(const scene::Bounds& tight, const Quantization& q);

// The stored integer of `v` along `axis`; throws std::runtime_error if it leaves int32.
int32_t quantize(const Quantization& q, int axis, double v);

}  // namespace lookout::index
