// lookout::Renderer: one Context, one gpu::Renderer and the scene's gpu::Points (and gpu::Objects
// for a scene with meshes) kept for the renderer's life. upload(), drawFrame() and cullFrame() are
// the only calls into the frame driver (host/gpu/renderer.h) in the API; the frame is
// made as `lookout render` makes it (app/render/render_frame.cpp), so the same scene and camera
// give the same pixels.
#include "api/convert.h"
#include "api/guard.h"
#include "api/scene_impl.h"
#include "lookout/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

namespace lookout::v1 {

struct Renderer::Impl {
  explicit Impl(const RendererOptions& o);
  RendererOptions options;
  gpu::Context ctx;
  gpu::Renderer renderer;
  gpu::Points points;
  std::optional<gpu::Objects> objects;
  gpu::DrawPath path = gpu::DrawPath::PerObjectFallback;
  // The scene on the device, by identity only: a weak reference keeps its control block (so no
  // new scene can take its place unnoticed) without keeping the scene, or the caller's arrays a
  // scene from memory reads, alive.
  std::weak_ptr<const Scene::Impl> uploaded;
  uint32_t messagesSeen = 0;
};

namespace {

gpu::ContextOptions contextOptions(const RendererOptions& o) {
  if (o.width < 1 || o.width > 16384 || o.height < 1 || o.height > 16384)
    api::usage("size: expected 1..16384 each, got " + std::to_string(o.width) + "x" +
               std::to_string(o.height));
  gpu::ContextOptions c = gpu::contextOptionsFromEnvironment();
  if (!o.device.empty()) c.device = o.device;
  c.validation = c.validation || o.validate;
  return c;
}

// The validation layer's messages since the last call: the call that caused them fails.
void checkValidation(Renderer::Impl& r) {
  if (!r.ctx.validationEnabled()) return;
  const uint32_t n = r.ctx.validationMessages();
  if (n == r.messagesSeen) return;
  const uint32_t fresh = n - r.messagesSeen;
  r.messagesSeen = n;
  throw Error(ErrorKind::Validation,
              std::to_string(fresh) + " Vulkan validation messages (see above)");
}

// --- the calls into the frame driver -----------------------------------------------------------

// The scene's points, colours and objects on the device, unless they are there already.
void upload(Renderer::Impl& r, const std::shared_ptr<const Scene::Impl>& scene) {
  if (!r.uploaded.expired() && !r.uploaded.owner_before(scene) && !scene.owner_before(r.uploaded))
    return;
  r.uploaded.reset();
  const scene::SceneSource& s = scene->source;
  try {
    if (const auto& m = scene->memory) {
      // The caller's arrays converted straight into the upload (no host copy).
      r.points.set(m->count,
                   [&](uint64_t first, std::span<glm::vec4> out) { m->fillPoints(first, out); });
      if (m->colorsDrawn)
        r.points.setColors(
            [&](uint64_t first, std::span<uint32_t> out) { m->fillColors(first, out); });
      else
        r.points.setColors(s.scene.colors);  // Intensity or Class colours, or the depth ramp
    } else {
      r.points.set(s.scene.points);
      r.points.setColors(s.scene.colors);  // none: the depth ramp
    }
    r.objects.reset();
    if (s.hasObjects) {
      r.objects.emplace(r.ctx, s.meshes);
      r.path = r.objects->supports(gpu::DrawPath::IndirectCount) ? gpu::DrawPath::IndirectCount
                                                                 : gpu::DrawPath::PerObjectFallback;
      r.objects->set(s.objects.spheres, s.objects.meshIds);
    }
  } catch (const std::runtime_error& e) {
    throw Error(ErrorKind::Runtime,
                "scene: cannot upload its " + std::to_string(scene->pointCount()) + " points and " +
                    std::to_string(s.objects.spheres.size()) + " objects: " + e.what());
  }
  r.uploaded = scene;
}

// Cull and draw one frame as `lookout render` does (render_frame.cpp's frameInputs and
// renderFrame), read back what `request` asks.
void drawFrame(Renderer::Impl& r, const scene::SceneSource& source, const api::InCamera& camera,
               gpu::ViewSettings view, const api::InCullSettings& cull,
               gpu::ReadbackRequest request) {
  const scene::DepthRamp ramp = scene::depthRamp(source, camera);
  view.depthNear = ramp.depthNear;
  view.depthFar = ramp.depthFar;
  r.renderer.run({.points = &r.points,
                  .objects = r.objects ? &*r.objects : nullptr,
                  .cull = gpu::makeCullParams(camera, cull),
                  .objectCull = gpu::makeObjectCameraParams(camera, cull),
                  .path = r.path,
                  .view = view,
                  .raster = gpu::RasterKind::Auto,  // as `lookout render` by default
                  .readback = request});
}

api::InCullStats cullFrame(Renderer::Impl& r, const gpu::CullParams& params,
                           gpu::CullOutput& output) {
  return r.renderer.run({.points = &r.points, .cull = params, .survivors = &output}).stats;
}

// --- the images --------------------------------------------------------------------------------

float srgbToLinear(double v) {
  return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

// The command line's checks of its view options (app/cli/view_options.cpp), named for the API.
gpu::ViewSettings viewSettings(const Renderer::Impl& r, const Camera& camera,
                               const RenderOptions& o) {
  gpu::ViewSettings view;
  view.width = r.options.width;
  view.height = r.options.height;
  if (camera.orthoWidth != 0.0 && !(camera.orthoWidth > 0.0 && camera.orthoWidth < 3.4e38))
    api::usage("orthoWidth: expected a width > 0 in world units (or 0), got " +
               std::to_string(camera.orthoWidth));
  if (camera.orthoWidth == 0.0 && !(camera.fovY > 0.0 && camera.fovY < std::acos(-1.0)))
    api::usage("fovY: expected radians in (0, pi), got " + std::to_string(camera.fovY));
  if (!(o.nearPlane > 0.0f && o.farPlane > o.nearPlane && o.farPlane < 3.4e38f))
    api::usage("nearPlane/farPlane: expected 0 < near < far < 3.4e38, got near " +
               std::to_string(o.nearPlane) + ", far " + std::to_string(o.farPlane));
  if (!(o.pointSize >= 1.0f && o.pointSize <= 64.0f))
    api::usage("pointSize: expected 1..64 pixels, got " + std::to_string(o.pointSize));
  view.fovYRadians = camera.fovY;
  view.orthoWidth = camera.orthoWidth;
  view.nearPlane = o.nearPlane;
  view.farPlane = o.farPlane;
  view.pointSize = o.pointSize;
  if (o.background) {
    const auto& c = *o.background;
    for (const double v : c)
      if (!(v >= 0.0 && v <= 1.0))
        api::usage("background: expected r,g,b, each 0..1 as it appears in the image, got " +
                   std::to_string(v));
    view.background = glm::vec4(srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2]), 1);
  }
  return view;
}

api::InCullSettings frameCull(const RenderOptions& o, const gpu::ViewSettings& view) {
  CullOptions c;
  c.mode = o.cullMode;
  c.tolerance = o.tolerance;
  c.farPlane = view.farPlane;
  c.aspect = double(view.width) / view.height;
  Camera lens;
  lens.fovY = view.fovYRadians;
  lens.orthoWidth = view.orthoWidth;
  api::InCullSettings s = api::cullSettings(lens, c);
  if (s.mode == api::InCullMode::Frustum) s.tolerance = std::max(s.tolerance, view.nearPlane);
  return s;
}

void checkOut(const char* what, size_t size, size_t want, bool asked) {
  if (asked && size != want)
    api::usage(std::string(what) + ": expected room for " + std::to_string(want) + " values, got " +
               std::to_string(size));
}

}  // namespace

Renderer::Impl::Impl(const RendererOptions& o)
    : options(o), ctx(contextOptions(o)), renderer(ctx), points(ctx) {}

Renderer::Renderer(const RendererOptions& options)
    : impl_(api::guarded([&] { return std::make_unique<Impl>(options); })) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::render(const Scene& scene, const Camera& camera, const RenderOptions& options,
                      const ImageOut& out) {
  Impl& r = *impl_;
  api::guarded([&] {
    const gpu::ViewSettings view = viewSettings(r, camera, options);
    const size_t pixels = size_t(view.width) * view.height;
    checkOut("rgba", out.rgba.size(), 4 * pixels, true);
    checkOut("depth", out.depth.size(), pixels, options.depth);
    checkOut("index", out.index.size(), pixels, options.index);
    const api::InCullSettings cull = frameCull(options, view);
    upload(r, scene.impl());
    const gpu::ReadbackRequest request{options.depth, options.index};
    drawFrame(r, scene.impl()->source, api::internalCamera(camera), view, cull, request);
    checkValidation(r);
    std::memcpy(out.rgba.data(), r.renderer.pixels().data(), 4 * pixels);
    if (options.depth) {
      const std::vector<float> z = image::viewDepths(
          r.renderer.depthTexels(), r.renderer.depthFormat() == VK_FORMAT_X8_D24_UNORM_PACK32,
          gpu::projection(view));
      std::copy(z.begin(), z.end(), out.depth.begin());
    }
    if (options.index) std::ranges::copy(r.renderer.pixelIndices(), out.index.begin());
  });
}

Image Renderer::render(const Scene& scene, const Camera& camera, const RenderOptions& options) {
  Image image;
  image.width = impl_->options.width;
  image.height = impl_->options.height;
  const size_t pixels = size_t(image.width) * image.height;
  image.rgba.resize(4 * pixels);
  if (options.depth) image.depth.resize(pixels);
  if (options.index) image.index.resize(pixels);
  render(scene, camera, options, ImageOut{image.rgba, image.depth, image.index});
  return image;
}

CullResult Renderer::cull(const Scene& scene, const Camera& camera, const CullOptions& options) {
  Impl& r = *impl_;
  return api::guarded([&] {
    const gpu::CullParams params =
        gpu::makeCullParams(api::internalCamera(camera), api::cullSettings(camera, options));
    upload(r, scene.impl());
    gpu::CullOutput output;
    const api::InCullStats stats = cullFrame(r, params, output);
    checkValidation(r);
    CullResult result;
    result.indices = std::move(output.indices);
    result.positions.resize(3 * output.survivors.size());
    for (size_t i = 0; i < output.survivors.size(); ++i)
      for (int k = 0; k < 3; ++k) result.positions[3 * i + k] = output.survivors[i][k];
    result.stats = api::publicStats(stats);
    return result;
  });
}

uint32_t Renderer::width() const {
  return impl_->options.width;
}
uint32_t Renderer::height() const {
  return impl_->options.height;
}
std::string Renderer::deviceName() const {
  return impl_->ctx.info().name;
}
uint32_t Renderer::validationMessages() const {
  return impl_->ctx.validationEnabled() ? impl_->ctx.validationMessages() : 0;
}

void writePng(const std::string& path, const Image& image) {
  api::guarded([&] {
    if (image.rgba.size() != size_t(4) * image.width * image.height)
      api::usage("image: expected " + std::to_string(4 * size_t(image.width) * image.height) +
                 " bytes of RGBA, got " + std::to_string(image.rgba.size()));
    io::writePng(path, image.rgba, image.width, image.height);
  });
}

}  // namespace lookout::v1
