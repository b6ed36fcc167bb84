#include "app/render/render_report.h"

#include "app/cli/axes_options.h"
#include "app/cli/report.h"

#include <cstdio>
#include <string>

namespace lookout::app {

void printCamera(const char* label, const Camera& world, const scene::FileAxes& axes) {
  const Camera c = fileCamera(world, axes);
  const glm::dvec3 o = lookout::out(c.R), u = lookout::up(c.R), r = lookout::right(c.R);
  std::printf(
      "%s  eye (%.9g, %.9g, %.9g)  Out (%.4f, %.4f, %.4f)  Up (%.4f, %.4f, %.4f)  "
      "Right (%.4f, %.4f, %.4f)\n",
      label, c.eye.x, c.eye.y, c.eye.z, o.x, o.y, o.z, u.x, u.y, u.z, r.x, r.y, r.z);
  if (c.fallbackAxis)
    std::printf("note    World Up was parallel to Out; used (%g, %g, %g) instead\n",
                c.fallbackAxis->x, c.fallbackAxis->y, c.fallbackAxis->z);
}

void printDevice(const gpu::Context& ctx) {
  std::printf("device  %s%s\n", ctx.info().name.c_str(),
              ctx.validationEnabled() ? " (validation: core + synchronization)" : "");
}

void printSceneNote(const scene::SceneSource& s) {
  if (!s.mesh) return;
  const scene::MeshNote& m = *s.mesh;
  // The sphere is the world's; the line speaks the file's coordinates.
  const glm::dvec3 centre = scene::fromWorld(s.axes, glm::dvec3(glm::vec3(m.sphere)));
  std::string meshes;
  if (m.meshes > 1) meshes = ", " + std::to_string(m.meshes) + " meshes (an object each)";
  std::printf(
      "mesh    %s (%s): %zu triangles%s, bounding sphere centre (%.4g, %.4g, %.4g) "
      "radius %.4g%s\n",
      m.path.c_str(), m.formatName.c_str(), m.triangles, meshes.c_str(), centre.x, centre.y,
      centre.z, m.sphere.w, s.fromFile ? "" : "; scaled to each object's radius");
}

// "objects 10000 in, 5120 kept, 4880 culled (48.8%, ...): ..., 0 non-finite; draw path
// IndirectCount, 1 indirect call"
void printFrameStats(const scene::SceneSource& source, const gpu::FrameResult& f) {
  if (!source.hasObjects || !source.scene.points.empty()) printCullStats(stdout, f.stats);
  // An image of the background alone is said so on stderr, where a script looks for trouble.
  const CullStats& p = f.stats;
  if (p.kept == 0 && (!f.objects || f.objects->stats.kept == 0)) {
    const std::string why = p.pointsIn == 0 && !f.objects ? "the scene has no points"
                            : p.nonFinite == p.pointsIn && !f.objects
                                ? "all " + std::to_string(p.pointsIn) + " points are non-finite"
                                : "everything was culled";
    std::fprintf(stderr, "lookout: warning: nothing was drawn: %s\n", why.c_str());
  }
  if (!f.objects) return;
  printObjectCounts(stdout, f.objects->stats);
  std::printf("; draw path %s, %u indirect call%s\n", gpu::drawPathName(f.objects->path),
              f.objects->drawCalls, f.objects->drawCalls == 1 ? "" : "s");
}

void printStages(const Stages& stages) {
  std::printf("time  ");
  for (const auto& [name, ms] : stages) std::printf("  %s %.1f ms", name, ms);
  std::printf("\n");
}

io::Json stagesJson(const Stages& stages) {
  io::Json j = io::Json::object();
  for (const auto& [name, ms] : stages) j[name] = ms;
  return j;
}

void addFrameJson(io::Json& j, const Camera& camera, const gpu::FrameResult& f) {
  const glm::dvec3 o = lookout::out(camera.R);
  j["eye"] = {camera.eye.x, camera.eye.y, camera.eye.z};
  j["out"] = {o.x, o.y, o.z};
  j["stats"] = cullStatsJson(f.stats);
  if (f.objects) {
    io::Json objects = objectCountsJson(f.objects->stats);
    objects["draw_path"] = gpu::drawPathName(f.objects->path);
    objects["draw_calls"] = f.objects->drawCalls;
    j["objects"] = objects;
  }
  if (f.gpu.valid)
    j["gpu_ms"] = {{"cull", f.gpu.cullMs}, {"draw", f.gpu.drawMs}, {"copy", f.gpu.copyMs}};
  j["compute_invocations"] = f.computeInvocations;
  j["raster"] = f.raster;
}

io::Json frameStatsJson(const Camera& camera, const gpu::FrameResult& frame, const Stages& stages) {
  io::Json j = io::Json::object();
  addFrameJson(j, camera, frame);
  j["stages_ms"] = stagesJson(stages);
  return j;
}

}  // namespace lookout::app
