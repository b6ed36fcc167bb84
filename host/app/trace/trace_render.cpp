#include "app/trace/trace_render.h"

#include "app/trace/trace.h"

#include <vector>

namespace lookout::app {

void traceRenderFrame(const std::string& dir, const CameraSetup& setup, const Camera& camera,
                      const FrameInputs& in, const scene::SceneSource& source, const Gpu& g) {
  const uint32_t w = in.view.width, h = in.view.height;
  const std::vector<uint8_t> last(g.renderer.pixels().begin(), g.renderer.pixels().end());
  if (in.observer) writeTraceImage(dir, "observer.png", g.renderer.observerPixels(), w, h);
  writeTraceCamera(dir, setup, camera, in.cull);

  gpu::CullOutput out;
  g.renderer.run({.points = &g.points, .cull = in.cull, .survivors = &out});
  writeTracePoints(dir, source.scene.points, out);
  if (!g.objects) {
    writeTraceImage(dir, "image_1_points.png", last, w, h);
    return;
  }
  std::vector<gpu::DrawIndexedCmd> commands;
  g.renderer.run(
      {.objects = g.objects, .objectCull = in.objects, .path = g.path, .commands = &commands});
  writeTraceObjects(dir, source.objects.spheres, source.objects.meshIds, in.objects, g.path,
                    commands);
  // The meshes are drawn after the points into the same target: the points alone are the image
  // between the two passes.
  gpu::FrameDesc points = frameDesc(g, in);
  points.objects = nullptr;
  points.observer = nullptr;
  g.renderer.run(points);
  writeTraceImage(dir, "image_1_points.png", g.renderer.pixels(), w, h);
  writeTraceImage(dir, "image_2_meshes.png", last, w, h);
}

}  // namespace lookout::app
