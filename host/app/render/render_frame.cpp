#include "app/render/render_frame.h"

#include "app/render/index_scene.h"
#include "io/compose.h"
#include "scene/observer_legend.h"

namespace lookout::app {

FrameInputs frameInputs(const Camera& fileCamera, const CullSettings& cull, gpu::ViewSettings view,
                        ObserverMode observer, const scene::SceneSource& source) {
  // The camera is in the file's coordinates; the points are relative to its origin.
  Camera camera = fileCamera;
  camera.eye -= source.scene.origin;
  const scene::DepthRamp ramp = scene::depthRamp(source, camera);
  view.depthNear = ramp.depthNear;
  view.depthFar = ramp.depthFar;
  FrameInputs in{view, gpu::makeCullParams(camera, cull), gpu::makeObjectCameraParams(camera, cull),
                 std::nullopt};
  if (observer != ObserverMode::None)
    in.observer = gpu::makeObserverView(camera, in.cull, in.view, source.scene.boundsMin,
                                        source.scene.boundsMax);
  return in;
}

gpu::FrameDesc frameDesc(const Gpu& g, const FrameInputs& in) {
  return {.points = &g.points,
          .objects = g.objects,
          .cull = in.cull,
          .objectCull = in.objects,
          .path = g.path,
          .view = in.view,
          .raster = g.raster,
          .readback = g.readback,
          .observer = in.observer ? &*in.observer : nullptr,
          .overLast = in.overLast};
}

gpu::FrameResult renderFrame(const Gpu& g, const FrameInputs& in, const FrameInputs* next) {
  if (g.index) {
    g.index->prepare(in, g.renderer, *g.nodes, g.points);
    if (next) g.index->prefetch(*next);
  }
  return g.renderer.run(frameDesc(g, in));
}

OutImage outImage(ObserverMode observer, const gpu::Renderer& renderer,
                  const gpu::ViewSettings& view, std::vector<uint8_t>& scratch) {
  switch (observer) {
    case ObserverMode::None:
      return {renderer.pixels(), view.width, view.height};
    case ObserverMode::Only:
      return {
          scene::withObserverLegend(renderer.observerPixels(), view.width, view.height, scratch),
          view.width, view.height};
    case ObserverMode::SideBySide:
      break;
  }
  io::sideBySide(renderer.pixels(), renderer.observerPixels(), view.width, view.height, scratch);
  scene::drawObserverLegend({scratch, 2 * view.width, view.height}, view.width, view.width);
  return {scratch, 2 * view.width, view.height};
}

}  // namespace lookout::app
