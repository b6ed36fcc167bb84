#include "gpu/point_renderer.h"

#include "gpu/compute_raster.h"
#include "gpu/object_renderer.h"
#include "gpu/pipeline_raster.h"
#include "vk/check.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace lookout::gpu {

namespace {

std::string mib(uint64_t bytes) {
  return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB";
}

}  // namespace

PointRenderer::PointRenderer(const Context& ctx)
    : ctx_(ctx),
      limits_(cullLimitsOf(ctx)),
      submitter_(ctx),
      clock_(ctx),
      stable_(kernelCode(ctx, CullKernel::Stable)),
      cull_(ctx),
      pipeline_(std::make_unique<PipelineRaster>(ctx)),
      raster_(pipeline_.get()) {
  readback_.r = this;
  params_ = Buffer(ctx, sizeof(CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  setPoints({});
}

void PointRenderer::setLimits(const CullLimits& limits) {
  limits_ = limits;
  chunks_ = planChunks(count_, limits_);
  cull_.bind(cullBindings(), chunks_, limits_.maxGroups);
  pipeline_->bindCull(rasterBindings());
  if (compute_) compute_->bindCull(rasterBindings());
  if (viewReadback_) viewReadback_->bindCull(rasterBindings());
}

RasterBindings PointRenderer::rasterBindings() const {
  return {&survivors_, &drawCmds_,       &survivorIndex_, pointColors_ ? &colors_ : nullptr,
          chunks_,     limits_.maxGroups};
}

void PointRenderer::setColors(std::span<const uint32_t> colors) {
  if (!colors.empty() && colors.size() != count_)
    throw std::invalid_argument(std::to_string(colors.size()) + " colours for " +
                                std::to_string(count_) + " points");
  pointColors_ = !colors.empty();
  if (pointColors_) {
    if (colors_.size < colors.size_bytes())
      colors_ = Buffer(ctx_, colors.size_bytes(),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryUse::DeviceLocal);
    upload(ctx_, submitter_, colors_, std::as_bytes(colors));
  }
  setLimits(limits_);
}

CullBindings PointRenderer::cullBindings() const {
  return {&params_, &points_, &survivors_, &drawCmds_, &segmentStats_, &survivorIndex_};
}

uint32_t PointRenderer::segmentCount() const {
  return uint32_t((uint64_t(count_) + kPointsPerSegment - 1) / kPointsPerSegment);
}

void PointRenderer::setPoints(std::span<const glm::vec4> points) {
  // Check everything before Vulkan sees a request it cannot meet (streaming is later work).
  const uint64_t n = points.size();
  if (n > UINT32_MAX) throw std::runtime_error(std::to_string(n) + " points exceed 2^32");
  const uint64_t segments = (n + kPointsPerSegment - 1) / kPointsPerSegment;
  const uint64_t pointBytes = std::max<uint64_t>(n * sizeof(vec4), sizeof(vec4));
  const uint64_t total = 2 * pointBytes + n * sizeof(uint32_t) +
                         segments * (sizeof(DrawCmd) + sizeof(SegmentStats)) * 2;
  if (ctx_.largestDeviceLocalHeap && total > ctx_.largestDeviceLocalHeap)
    throw std::runtime_error(std::to_string(n) + " points need " + mib(total) +
                             " of device memory; the largest heap of '" + ctx_.info().name +
                             "' has " + mib(ctx_.largestDeviceLocalHeap));
  const uint64_t oneBuffer =
      std::min(ctx_.maxMemoryAllocationSize ? ctx_.maxMemoryAllocationSize : UINT64_MAX,
               ctx_.maxBufferSize ? ctx_.maxBufferSize : UINT64_MAX);
  if (pointBytes > oneBuffer)
    throw std::runtime_error(std::to_string(n) + " points need a " + mib(pointBytes) +
                             " buffer; '" + ctx_.info().name + "' allows at most " +
                             mib(oneBuffer));

  if (points_.size < pointBytes) {
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Also a vertex buffer: the observer view draws every input point.
    points_ = Buffer(ctx_, pointBytes,
                     storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                     MemoryUse::DeviceLocal);
    survivors_ =
        Buffer(ctx_, pointBytes,
               storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
               MemoryUse::DeviceLocal);
    survivorIndex_ = Buffer(ctx_, pointBytes / 4, storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            MemoryUse::DeviceLocal);
    survivorsReadback_ = Buffer();
    indexReadback_ = Buffer();
  }
  const VkDeviceSize cmdBytes = std::max<uint64_t>(segments, 1) * sizeof(DrawCmd);
  if (drawCmds_.size < cmdBytes) {
    drawCmds_ = Buffer(ctx_, cmdBytes,
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryUse::DeviceLocal);
    segmentStats_ = Buffer(ctx_, cmdBytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           MemoryUse::DeviceLocal);
    countsReadback_ =
        Buffer(ctx_, 2 * cmdBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  }
  upload(ctx_, submitter_, points_, std::as_bytes(points));
  count_ = uint32_t(n);
  pointColors_ = false;  // new points: their colours, if any, come with setColors
  setLimits(limits_);
}

void PointRenderer::writeParams(const CullParams& params) {
  // The previous frame has finished (its fence was waited for): the uniform can be rewritten.
  std::memcpy(params_.mapped, &params, sizeof(params));
}

void PointRenderer::Readback::record(VkCommandBuffer cmd) {
  const uint32_t segments = r->segmentCount();
  copyBuffer(cmd, r->drawCmds_, r->countsReadback_, 0, VkDeviceSize(segments) * sizeof(DrawCmd));
  copyBuffer(cmd, r->segmentStats_, r->countsReadback_, r->drawCmds_.size,
             VkDeviceSize(segments) * sizeof(SegmentStats));
  if (output) {
    copyBuffer(cmd, r->survivors_, r->survivorsReadback_, 0,
               VkDeviceSize(r->count_) * sizeof(vec4));
    copyBuffer(cmd, r->survivorIndex_, r->indexReadback_, 0,
               VkDeviceSize(r->count_) * sizeof(uint32_t));
  }
  // The copies' writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  if (view) view->record(cmd);  // the camera's depth (and indices), with their own barriers
}

void PointRenderer::Readback::collect() {
  if (view) view->collect();
  // Add up the segments: the stable kernel writes every one.
  const uint32_t segments = r->segmentCount();
  const auto* cmds = static_cast<const DrawCmd*>(r->countsReadback_.mapped);
  const auto* why = reinterpret_cast<const SegmentStats*>(
      static_cast<const char*>(r->countsReadback_.mapped) + r->drawCmds_.size);
  CullStats s;
  s.pointsIn = r->count_;
  for (uint32_t i = 0; i < segments; ++i) {
    if (cmds[i].vertexCount > kPointsPerSegment || cmds[i].firstVertex != i * kPointsPerSegment)
      throw std::runtime_error("segment " + std::to_string(i) + " has an invalid DrawCmd (" +
                               std::to_string(cmds[i].vertexCount) + " at " +
                               std::to_string(cmds[i].firstVertex) + ")");
    s.kept += cmds[i].vertexCount;
    s.nonFinite += why[i].nonFinite;
    s.behind += why[i].behind;
    s.beyondFar += why[i].beyondFar;
    s.outsideSides += why[i].outsideSides;
  }
  s.culled = s.pointsIn - std::min(s.kept, s.pointsIn);
  stats = s;
  if (!output) return;
  const auto* view4 = static_cast<const glm::vec4*>(r->survivorsReadback_.mapped);
  const auto* index = static_cast<const uint32_t*>(r->indexReadback_.mapped);
  output->drawCmds.assign(cmds, cmds + segments);
  output->segmentStats.assign(why, why + segments);
  output->survivors.clear();
  output->indices.clear();
  output->survivors.reserve(s.kept);
  output->indices.reserve(s.kept);
  for (const DrawCmd& c : output->drawCmds) {
    output->survivors.insert(output->survivors.end(), view4 + c.firstVertex,
                             view4 + c.firstVertex + c.vertexCount);
    output->indices.insert(output->indices.end(), index + c.firstVertex,
                           index + c.firstVertex + c.vertexCount);
  }
}

FrameResult PointRenderer::result(double submitToFenceMs) const {
  FrameResult result;
  result.stats = readback_.stats;
  result.segments = segmentCount();
  result.chunks = uint32_t(chunks_.size());
  result.computeInvocations = cull_.invocations();
  result.gpu = clock_.times();
  result.submitToFenceMs = submitToFenceMs;
  return result;
}

FrameResult PointRenderer::cull(const CullParams& params, CullOutput* output, CullKernel kernel) {
  if (output && survivorsReadback_.size < survivors_.size) {
    survivorsReadback_ =
        Buffer(ctx_, survivors_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    indexReadback_ =
        Buffer(ctx_, survivorIndex_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  }
  writeParams(params);
  cull_.setKernel(kernel == CullKernel::Stable ? stable_ : kernelCode(ctx_, kernel),
                  params.cullMode, output != nullptr);
  readback_.output = output;
  readback_.view = nullptr;
  const Frame frame = {clock_.start(),     &cull_,     clock_.afterCull(),
                       clock_.afterDraw(), &readback_, clock_.afterCopies()};
  return result(frame.run(submitter_));
}

FrameResult PointRenderer::render(const CullParams& params, const ViewSettings& view,
                                  const FrameLayers& layers) {
  const ObjectLayer* objects = layers.objects;
  if (objects) objects->renderer.setFrame(objects->params, objects->path, view);
  if (!view_ || view_->width() != view.width || view_->height() != view.height)
    view_ = std::make_unique<CameraView>(ctx_, view.width, view.height);
  if (layers.observer) {
    const ObserverView& o = *layers.observer;
    if (!observer_ || observer_->width() != o.view.width || observer_->height() != o.view.height)
      observer_ = std::make_unique<ObserverPass>(ctx_, o.view.width, o.view.height);
    const ObserverObjects seen{objects ? &objects->renderer : nullptr,
                               objects ? objects->params : ObjectFrameParams{}};
    observer_->set(points_, count_, params, o, objects ? &seen : nullptr);
  }
  writeParams(params);
  // The rasterizers find a point's colour, and --index-out its index, by the survivor's input
  // index.
  cull_.setKernel(stable_, params.cullMode, pointColors_ || request_.index);
  // Over the last frame: the same rasterizer, whatever `auto` would pick for these points.
  if (!overLast_ || !raster_) raster_ = chooseRaster(view);
  const PointDraw draw = {&survivors_, &drawCmds_,  segmentCount(),  makeDrawParams(view),
                          view.width,  view.height, view.background, overLast_};
  raster_->set(draw);
  view_->set(view.background, {raster_, objects ? &objects->renderer.draw() : nullptr}, overLast_);
  view_->readDepth(request_.any());
  if (request_.any()) {
    if (!viewReadback_) {
      viewReadback_ = std::make_unique<ViewReadback>(ctx_);
      viewReadback_->bindCull(rasterBindings());
    }
    viewReadback_->set(*view_, draw, request_);
  }
  readback_.view = request_.any() ? viewReadback_.get() : nullptr;
  readback_.output = nullptr;
  ObjectRenderer* o = objects ? &objects->renderer : nullptr;
  const Frame frame = {
      clock_.start(),      &cull_,      o ? &o->cullPass() : nullptr,
      clock_.afterCull(),  view_.get(), layers.observer ? observer_.get() : nullptr,
      clock_.afterDraw(),  &readback_,  o ? &o->readbackPass() : nullptr,
      clock_.afterCopies()};
  FrameResult r = result(frame.run(submitter_));
  r.raster = raster_->name();
  if (objects) {
    objects->result = o->frame();
    objects->result.submitToFenceMs = r.submitToFenceMs;
  }
  return r;
}

const char* rasterKindName(RasterKind kind) {
  switch (kind) {
    case RasterKind::Auto:
      return "auto";
    case RasterKind::Pipeline:
      return "pipeline";
    case RasterKind::Compute:
      return "compute";
    case RasterKind::Compute32:
      return "compute32";
  }
  return "?";
}

void PointRenderer::setRaster(RasterKind kind, RasterSplit split) {
  if (kind == RasterKind::Compute || kind == RasterKind::Compute32) {
    const bool packed = kind == RasterKind::Compute;
    auto* made = static_cast<ComputeRaster*>(compute_.get());
    if (!made || (std::string(made->name()) == "compute") != packed || split != rasterSplit_) {
      compute_.reset();  // the old one first: a throw below leaves no half-made rasterizer
      rasterSplit_ = split;
      auto raster = std::make_unique<ComputeRaster>(ctx_, packed, split);
      raster->bindCull(rasterBindings());
      raster->keepWords(keepWords_);
      compute_ = std::move(raster);
    }
  }
  rasterKind_ = kind;
}

PointRaster* PointRenderer::chooseRaster(const ViewSettings& view) {
  if (rasterKind_ == RasterKind::Pipeline) return pipeline_.get();
  if (rasterKind_ == RasterKind::Auto) {
    // No points: the pipeline draws nothing for free, the compute rasterizer would still clear
    // and resolve the whole image.
    if (count_ == 0) return pipeline_.get();
    const bool fits = targetFillable(ctx_) && ComputeRaster::fits(ctx_, view.width, view.height);
    if (!fits) return pipeline_.get();
    if (!compute_)
      setRaster(ctx_.features.int64Atomics ? RasterKind::Compute : RasterKind::Compute32);
    rasterKind_ = RasterKind::Auto;
  }
  return compute_.get();
}

void PointRenderer::keepRasterWords(bool keep) {
  keepWords_ = keep;
  if (compute_) static_cast<ComputeRaster&>(*compute_).keepWords(keep);
}

std::span<const glm::uvec2> PointRenderer::rasterWords() const {
  if (!compute_ || raster_ != compute_.get()) return {};
  return static_cast<const ComputeRaster&>(*compute_).words();
}

std::span<const uint32_t> PointRenderer::depthTexels() const {
  return request_.any() && viewReadback_ ? viewReadback_->depthTexels()
                                         : std::span<const uint32_t>{};
}

std::span<const uint32_t> PointRenderer::pixelIndices() const {
  return request_.index && viewReadback_ ? viewReadback_->indices() : std::span<const uint32_t>{};
}

std::span<const uint8_t> PointRenderer::observerPixels() const {
  if (!observer_) return {};
  return observer_->pixels();
}

std::span<const uint8_t> PointRenderer::pixels() const {
  if (!view_) return {};
  return view_->pixels();
}

}  // namespace lookout::gpu
