#include "gpu/renderer.h"

#include <cstring>
#include <stdexcept>

namespace lookout::gpu {

Renderer::Renderer(const Context& ctx)
    : ctx_(ctx),
      submitter_(ctx),
      clock_(ctx),
      params_(ctx, sizeof(CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload),
      stable_(kernelCode(ctx, CullKernel::Stable)),
      cull_(ctx),
      pointReadback_(ctx),
      rasters_(ctx) {}

FrameResult Renderer::run(const FrameDesc& f) {
  if (f.objects) f.objects->checkPath(f.path);
  if (!f.points && (f.readback.any() || f.observer || f.survivors))
    throw std::invalid_argument(
        "a frame without points has no survivors, depth, point indices or observer's view");
  if (f.nodes && !f.nodeTests)
    throw std::invalid_argument("a frame with nodes needs somewhere to put their tests");
  if (f.points) bind(*f.points);
  // Each entry sets its pass up for this frame, in this order (the camera's pass draws the
  // objects the objects cull set up), or is null when the frame does not have its part. A new
  // pass is a class, its part in FrameDesc and one entry here.
  const Frame frame = {clock_.start(),
                       nodeCull(f),    // NodeCullPass
                       pointCull(f),   // CullPass
                       objectCull(f),  // ObjectCullPass
                       clock_.afterCull(),
                       camera(f),    // CameraPass: the points' PointRaster, then the ObjectDraw
                       observer(f),  // ObserverPass
                       clock_.afterDraw(),
                       pointReadback(f),   // PointReadback
                       pixelReadback(f),   // PixelReadback
                       objectReadback(f),  // ObjectReadback
                       nodeReadback(f),    // NodeReadback
                       clock_.afterCopies()};
  FrameResult r;
  r.submitToFenceMs = frame.run(submitter_);
  r.gpu = clock_.times();
  if (f.points) {
    r.stats = pointReadback_.stats();
    r.segments = f.points->segmentCount();
    r.chunks = uint32_t(f.points->chunks().size());
    r.computeInvocations = cull_.invocations();
    if (f.view) r.raster = raster_->name();
  }
  if (f.objects) {
    r.objects = objectReadback_->result();
    r.objects->drawCalls = f.view ? objectDraw_->calls() : 0;
  }
  return r;
}

void Renderer::bind(const Points& points) {
  if (points.version() == boundVersion_) return;
  cull_.bind(points.cullBindings(params_), points.chunks(), points.maxGroups());
  rasters_.bind(points.rasterBindings());
  if (pixelReadback_) pixelReadback_->bindCull(points.rasterBindings());
  boundVersion_ = points.version();
}

Pass* Renderer::nodeCull(const FrameDesc& f) {
  if (!f.nodes) return nullptr;
  if (!nodeCull_) {
    nodeCull_ = std::make_unique<NodeCullPass>(ctx_);
    nodeReadback_ = std::make_unique<NodeReadback>(ctx_);
  }
  nodeCull_->set(*f.nodes, f.nodeCull);
  return nodeCull_.get();
}

Pass* Renderer::pointCull(const FrameDesc& f) {
  if (!f.points) return nullptr;
  // The previous frame has finished (its fence was waited for): the uniform can be rewritten.
  std::memcpy(params_.mapped, &f.cull, sizeof(f.cull));
  // The rasterizers find a point's colour, and --index-out its index, by the survivor's input
  // index.
  const bool index = f.survivors || (f.view && (f.points->hasColors() || f.readback.index));
  cull_.setKernel(f.kernel == CullKernel::Stable ? stable_ : kernelCode(ctx_, f.kernel),
                  f.cull.cullMode, index);
  return &cull_;
}

Pass* Renderer::objectCull(const FrameDesc& f) {
  if (!f.objects) return nullptr;
  if (!objectCull_) {
    objectCull_ = std::make_unique<ObjectCullPass>(ctx_);
    objectDraw_ = std::make_unique<ObjectDraw>(ctx_);
    objectReadback_ = std::make_unique<ObjectReadback>(ctx_);
  }
  objectCull_->set(*f.objects, f.objectCull, f.path);
  return objectCull_.get();
}

Pass* Renderer::camera(const FrameDesc& f) {
  if (!f.view) return nullptr;
  const ViewSettings& view = *f.view;
  if (!camera_ || camera_->width() != view.width || camera_->height() != view.height)
    camera_ = std::make_unique<CameraPass>(ctx_, view.width, view.height);
  PointRaster* points = nullptr;
  if (f.points) {
    // Over the last frame: the same rasterizer, whatever `auto` would pick for these points.
    if (!f.overLast || !raster_) {
      raster_ = nullptr;  // while choosing: a throw there may have freed the last one
      raster_ = &rasters_.choose(f.raster, f.split, f.points->count(), view);
    }
    draw_ = {&f.points->survivors(),
             &f.points->drawCmds(),
             f.points->segmentCount(),
             makeDrawParams(view),
             view.width,
             view.height,
             view.background,
             f.overLast};
    ComputeRaster* compute = rasters_.compute();
    if (compute && raster_ == compute) compute->keepWords(f.rasterWords);
    rasterWords_ = f.rasterWords;
    raster_->set(draw_);
    points = raster_;
  }
  ObjectDraw* meshes = nullptr;
  if (f.objects) {
    objectDraw_->set(*f.objects, f.objectCull, f.path, view);
    meshes = objectDraw_.get();
  }
  camera_->set(view.background, {points, meshes}, f.overLast);
  camera_->readDepth(f.readback.any());
  return camera_.get();
}

Pass* Renderer::observer(const FrameDesc& f) {
  if (!f.observer) return nullptr;
  const ObserverView& o = *f.observer;
  if (!observer_ || observer_->width() != o.view.width || observer_->height() != o.view.height)
    observer_ = std::make_unique<ObserverPass>(ctx_, o.view.width, o.view.height);
  std::optional<ObserverObjects> objects;
  if (f.objects) {
    if (!objectObserver_) objectObserver_ = std::make_unique<ObjectObserverDraw>(ctx_);
    objects = ObserverObjects{objectObserver_.get(), f.objects, f.objectCull};
  }
  observer_->set(f.points->positions(), f.points->count(), f.cull, o,
                 objects ? &*objects : nullptr);
  return observer_.get();
}

Pass* Renderer::pointReadback(const FrameDesc& f) {
  if (!f.points) return nullptr;
  pointReadback_.set(*f.points, f.survivors);
  return &pointReadback_;
}

Pass* Renderer::pixelReadback(const FrameDesc& f) {
  readback_ = f.view ? f.readback : ReadbackRequest{};
  if (!readback_.any()) return nullptr;
  if (!pixelReadback_) {
    pixelReadback_ = std::make_unique<PixelReadback>(ctx_);
    pixelReadback_->bindCull(f.points->rasterBindings());
  }
  pixelReadback_->set(*camera_, draw_, readback_);
  return pixelReadback_.get();
}

Pass* Renderer::objectReadback(const FrameDesc& f) {
  if (!f.objects) return nullptr;
  objectReadback_->set(*f.objects, f.path, f.commands);
  return objectReadback_.get();
}

Pass* Renderer::nodeReadback(const FrameDesc& f) {
  if (!f.nodes) return nullptr;
  nodeReadback_->set(*f.nodes, f.nodeTests);
  return nodeReadback_.get();
}

std::span<const uint8_t> Renderer::pixels() const {
  if (!camera_) return {};
  return camera_->pixels();
}

std::span<const uint8_t> Renderer::observerPixels() const {
  if (!observer_) return {};
  return observer_->pixels();
}

std::span<const uint32_t> Renderer::depthTexels() const {
  if (!readback_.any() || !pixelReadback_) return {};
  return pixelReadback_->depthTexels();
}

std::span<const uint32_t> Renderer::pixelIndices() const {
  if (!readback_.index || !pixelReadback_) return {};
  return pixelReadback_->indices();
}

std::span<const glm::uvec2> Renderer::rasterWords() const {
  const ComputeRaster* compute = rasters_.compute();
  if (!rasterWords_ || !compute || raster_ != compute) return {};
  return compute->words();
}

}  // namespace lookout::gpu
