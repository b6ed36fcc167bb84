// The renderer: a Vulkan device, its pipelines and buffers, made once and reused for every frame
// (the first frame pays for the device; later ones only for the frame). One Renderer is used by
// one thread at a time; several renderers may run at once, one per thread.
#pragma once

#include "lookout/camera.h"
#include "lookout/cull.h"
#include "lookout/export.h"
#include "lookout/scene.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lookout {
// v1: the API's version in every mangled name (and apart from lookout's internal types).
inline namespace v1 {

struct RendererOptions {
  uint32_t width = 1280, height = 720;  // 1..16384 each
  // The Khronos validation layer: any message it reports makes the call that caused it throw
  // Error (Validation). Also on when LOOKOUT_VALIDATION=1.
  bool validate = false;
  std::string device;  // part of the device's name; empty: LOOKOUT_DEVICE, else the best one
};

// As the command line's --fov (the camera's fovY), --near, --far, --point-size, --background.
struct RenderOptions {
  float pointSize = 2;  // pixels, 1..64
  float nearPlane = 0.05f, farPlane = 500;
  // sRGB 0..1 as it appears in the image; empty: the tool's near-black.
  std::optional<std::array<double, 3>> background;
  bool depth = false;  // also the depth image
  bool index = false;  // also the index image
  // What the frame's cull keeps (--cull-mode, --tolerance); Frustum's far plane is farPlane and
  // its tolerance at least nearPlane, its aspect the renderer's (CullOptions' are unused).
  CullMode cullMode = CullMode::Behind;
  float tolerance = 0;
};

inline constexpr uint32_t kNoPoint = 0xFFFFFFFFu;  // an index-image pixel no point won

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // 4 per pixel, sRGB, row 0 at the top
  // When asked: each pixel's distance along Out (view z), NaN where nothing was drawn.
  std::vector<float> depth;
  // When asked: the input index of the point each pixel shows, kNoPoint where none (or a mesh).
  std::vector<uint32_t> index;
};

// Where a render writes, for callers that own the memory (width * height elements each; an
// empty span is not written).
struct ImageOut {
  std::span<uint8_t> rgba;  // 4 per pixel
  std::span<float> depth;
  std::span<uint32_t> index;
};

class LOOKOUT_API Renderer {
 public:
  // Throws Error (Runtime) when there is no Vulkan device (naming the Debian package), Error
  // (Usage) for a size out of range.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Culls and draws `scene` from `camera`. The scene is uploaded on its first frame and kept
  // until another scene is drawn.
  Image render(const Scene& scene, const Camera& camera, const RenderOptions& options = {});
  // The same into the caller's memory. Throws Error (Usage) for a span of the wrong size, or
  // one that is missing for an image `options` asks for.
  void render(const Scene& scene, const Camera& camera, const RenderOptions& options,
              const ImageOut& out);
  // The cull alone, on the GPU.
  CullResult cull(const Scene& scene, const Camera& camera, const CullOptions& options = {});

  uint32_t width() const;
  uint32_t height() const;
  std::string deviceName() const;
  uint32_t validationMessages() const;  // since the renderer was made (0 without validation)

  struct Impl;  // the library's (host/api/)

 private:
  std::unique_ptr<Impl> impl_;
};

// The image as a PNG (RGBA8, the tool's encoder), written whole or not at all.
LOOKOUT_API void writePng(const std::string& path, const Image& image);

}  // namespace v1
}  // namespace lookout
