#include "app/cull_options.h"

#include "app/report.h"
#include "gpu/point_renderer.h"

#include <cmath>
#include <stdexcept>

namespace lookout::app {

void addCullOptions(CLI::App& cmd, CullArgs& a) {
  cmd.add_option("--tolerance", a.tolerance,
                 "t: keep a point iff (p - eye).Out > t (the article's tolerance; 0 = behind the "
                 "camera, a near distance otherwise)")
      ->capture_default_str();
  cmd.add_option("--mode", a.mode,
                 "behind: the article's test only; frustum: also nearer than --far and inside the "
                 "four side planes of a --fov x --aspect view")
      ->capture_default_str();
  cmd.add_option("--fov", a.fovDegrees, "Frustum mode: vertical field of view, degrees")
      ->capture_default_str();
  cmd.add_option("--aspect", a.aspect, "Frustum mode: width / height")->capture_default_str();
  cmd.add_option("--far", a.far, "Frustum mode: far distance along Out")->capture_default_str();
}

gpu::CullParams makeParams(const Camera& camera, const CullArgs& a) {
  if (!std::isfinite(a.tolerance))
    throw std::invalid_argument("--tolerance: expected a finite number, got " +
                                std::to_string(a.tolerance));
  if (parseCullMode(a.mode) == gpu::kModeBehind)
    return gpu::makeCullParams(camera, float(a.tolerance));
  if (!(a.fovDegrees > 0 && a.fovDegrees < 180))
    throw std::invalid_argument("--fov: expected degrees in (0, 180), got " +
                                std::to_string(a.fovDegrees));
  if (!(a.aspect > 0 && std::isfinite(a.aspect)))
    throw std::invalid_argument("--aspect: expected a positive number, got " +
                                std::to_string(a.aspect));
  if (!(a.far > a.tolerance && std::isfinite(a.far)))
    throw std::invalid_argument("--far: expected a finite distance beyond --tolerance, got " +
                                std::to_string(a.far));
  return gpu::makeFrustumParams(camera, float(a.tolerance), float(a.far),
                                a.fovDegrees * 3.14159265358979323846 / 180.0, a.aspect);
}

gpu::ObjectFrameParams makeObjectParams(const Camera& camera, const CullArgs& a) {
  const gpu::CullParams p = makeParams(camera, a);  // validates the options
  if (p.mode == gpu::kModeBehind) return gpu::makeObjectFrameParams(camera, float(a.tolerance));
  return gpu::makeObjectFrustumParams(camera, float(a.tolerance), float(a.far),
                                      a.fovDegrees * 3.14159265358979323846 / 180.0, a.aspect);
}

}  // namespace lookout::app
