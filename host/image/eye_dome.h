// --shade edl: eye-dome lighting (Boucheny 2009; the default shading of Potree, CloudCompare's
// EDL filter), a post pass over the final image and its depth that darkens each drawn pixel by
// how far its neighbours are in front of it in log depth. It needs no normals, so it shows the
// shape of a point cloud that has none: edges and creases darken, flat faces stay as they are.
#pragma once

#include <cstdint>
#include <span>

namespace lookout::image {

struct EdlParams {
  float strength = 1.0f;  // Potree's edlStrength
  float radius = 1.4f;    // pixels to the neighbours (Potree's edlRadius)
};

// For each pixel drawn (viewZ not NaN): response = the mean over 8 neighbours at `radius`
// (directions k * 45 degrees, rounded to whole pixels) of max(0, log2 z - log2 z_neighbour),
// neighbours outside the image or not drawn counting 0; then its R, G, B bytes (sRGB as stored)
// are scaled by exp(-300 * strength * response), Potree's constants. Alpha and pixels with no
// nearer neighbour are left exactly as they were.
void eyeDomeLighting(std::span<uint8_t> rgba, std::span<const float> viewZ, uint32_t width,
                     uint32_t height, const EdlParams& params);

}  // namespace lookout::image
