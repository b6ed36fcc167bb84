// Composing images on the host before they are written: `render --observer side-by-side` puts
// the camera's view and the observer's in one PNG.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::io {

// Two RGBA8 images of width x height each, row 0 at the top, as one of 2*width x height: `left`
// in the left half, `right` in the right. Each span must hold at least width * height * 4 bytes
// (std::invalid_argument otherwise); only those are read. `out` is resized, so a caller can reuse
// it frame after frame without a new allocation.
void sideBySide(std::span<const uint8_t> left, std::span<const uint8_t> right, uint32_t width,
                uint32_t height, std::vector<uint8_t>& out);

}  // namespace lookout::io
