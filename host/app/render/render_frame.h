// One frame of `lookout render` on the GPU: what it is drawn with, the one function that runs
// it (gpu::Renderer::run), and the image --out receives. A single frame and every frame of a --path
// sequence go through here.
#pragma once

#include "cull/cull_settings.h"
#include "gpu/cull_params.h"
#include "gpu/objects.h"
#include "gpu/observer_view.h"
#include "gpu/points.h"
#include "gpu/renderer.h"
#include "scene/scene_source.h"
#include "vk/context.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace lookout::app {

class IndexScene;  // app/render/index_scene.h

// --observer: none, "only" (the observer's view alone) or "side-by-side" (both, 2W wide).
enum class ObserverMode { None, Only, SideBySide };

// The GPU side of a run, made once and reused by every frame.
struct Gpu {
  gpu::Context& ctx;
  gpu::Renderer& renderer;
  gpu::Points& points;
  gpu::Objects* objects;  // null for a scene of points only
  gpu::DrawPath path;
  gpu::RasterKind raster;         // --raster
  gpu::ReadbackRequest readback;  // --depth-out, --index-out, --shade
  // An index (--scene DIR): each frame's points are its nodes chosen from that frame's camera.
  IndexScene* index = nullptr;
  const gpu::Nodes* nodes = nullptr;  // the index's nodes, with it
};

// What a frame from one camera is drawn with.
struct FrameInputs {
  gpu::ViewSettings view;                     // with the depth ramp for this camera
  gpu::CullParams cull;                       // the points'
  gpu::ObjectCameraParams objects;            // the objects' (unused for a scene of points)
  std::optional<gpu::ObserverView> observer;  // unless ObserverMode::None
  bool overLast = false;                      // a streamed chunk: drawn over the last chunk's image
};
// The scene's depth ramp from `camera`, the points' and the objects' cull made from one
// CullSettings, and the observer placed from that cull.
FrameInputs frameInputs(const Camera& camera, const CullSettings& cull, gpu::ViewSettings view,
                        ObserverMode observer, const scene::SceneSource& source);

// The frame from one camera: the scene's points, its objects when it has some, the observer
// when asked. Cull and draw it, read back (the points' counts and times, the objects' counts).
gpu::FrameDesc frameDesc(const Gpu& g, const FrameInputs& in);
// With an index, its nodes for `in` are uploaded first, and `next` (the next frame of a path)
// has its nodes loaded on a thread while this frame draws.
gpu::FrameResult renderFrame(const Gpu& g, const FrameInputs& in,
                             const FrameInputs* next = nullptr);

// What --out receives of the last frame: the camera's view; with --observer the observer's; with
// --observer side-by-side both (left the camera's, right the observer's), composed in `scratch`.
struct OutImage {
  std::span<const uint8_t> pixels;
  uint32_t width, height;
};
OutImage outImage(ObserverMode observer, const gpu::Renderer& renderer,
                  const gpu::ViewSettings& view, std::vector<uint8_t>& scratch);

}  // namespace lookout::app
