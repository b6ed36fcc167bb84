// `lookout render --color`: what colour each point is drawn in, computed on the CPU into
// PointScene::colors (the ramps are in docs/conventions.md, "Point colours"):
//   file       the file's colours (the default where the file has them)
//   depth      the GPU's depth ramp (the default otherwise): colors left empty
//   height     a ramp over the height along World Up, 1st to 99th percentile
//   intensity  grey from the 1st to the 99th percentile of the intensity
//   class      a colour per ASPRS LAS class
//   solid:r,g,b one colour, each channel 0..1 as it appears in the PNG (like --background)
#pragma once

#include "scene/default_scene.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::scene {

enum class ColorKind { Auto, File, Depth, Height, Intensity, Class, Solid };

struct ColorMode {
  ColorKind kind = ColorKind::Auto;  // Auto: File if the scene has file colours, else Depth
  uint32_t solid = 0;                // RGBA8, for Solid
};

// Throws std::invalid_argument "--color: expected file, depth, ..., got 'TEXT'" (or naming the
// bad channel of solid:).
ColorMode parseColorMode(const std::string& text);
std::string colorModeName(const ColorMode& mode);  // "file", "solid:1,0.5,0", ...

// Fills s.colors for `mode`; `worldUp` is the height ramp's direction. Throws
// std::invalid_argument "--color intensity: <scene> has no intensity" when the scene lacks the
// attribute asked for. Returns the kind applied (Auto resolved).
ColorKind applyColorMode(PointScene& s, const ColorMode& mode, const glm::dvec3& worldUp);

// The ramps, for the tests and the docs: t in [0, 1] (clamped) to RGBA8.
uint32_t heightRamp(float t);
uint32_t classColor(uint8_t classification);

// The value at fraction q (0..1) of `values` sorted, from at most kPercentileSample of them
// evenly spaced in order (exact below that); NaNs are left out. 0 for no values.
inline constexpr size_t kPercentileSample = size_t(1) << 20;
double percentile(std::span<const float> values, double q);
// --color intensity's colours of `intensity` (one per point): its grey ramp.
std::vector<uint32_t> intensityColors(std::span<const float> intensity);

}  // namespace lookout::scene
