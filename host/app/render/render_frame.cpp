#include "app/render/render_frame.h"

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
  FrameInputs in{view, gpu::makeCullParams(camera, cull), gpu::makeObjectFrameParams(camera, cull),
                 std::nullopt};
  if (observer != ObserverMode::None)
    in.observer = gpu::makeObserverView(camera, in.cull, in.view, source.scene.boundsMin,
                                        source.scene.boundsMax);
  return in;
}

Frame renderFrame(const Gpu& g, const FrameInputs& in) {
  Frame f;
  f.path = g.path;
  gpu::FrameLayers layers;
  if (in.observer) layers.observer = &*in.observer;
  std::optional<gpu::ObjectLayer> objects;
  if (g.objects) {
    f.objects.emplace();
    objects.emplace(gpu::ObjectLayer{*g.objects, in.objects, g.path, *f.objects});
    layers.objects = &*objects;
  }
  f.points = g.renderer.render(in.cull, in.view, layers);
  return f;
}

OutImage outImage(ObserverMode observer, const gpu::PointRenderer& renderer,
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
