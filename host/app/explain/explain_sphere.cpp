#include "app/explain/explain_sphere.h"

#include "app/explain/explain_print.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace lookout::app {

void explainSphere(const Camera& c, const glm::dvec4& sphere, double tolerance, int step) {
  const glm::dvec3 centre(sphere);
  const double r = sphere.w;
  const double d = signedDistance(centre, c.eye, out(c.R));
  if (!std::isfinite(d)) throw std::runtime_error("explain: d = (c - eye) . Out overflows");
  const bool kept = sphereInFront(centre, r, c.eye, out(c.R), tolerance);
  const bool centreKept = pointInFront(centre, c.eye, out(c.R), tolerance);
  std::printf("\n%d. An object, \"a tolerance equal to the radius\": is the whole sphere behind?\n",
              step);
  std::printf("   c, r   = %s, %s\n", vec(centre).c_str(), fixed(r).c_str());
  std::printf("   Out    = %s, t = %s (--tolerance)\n", vec(out(c.R)).c_str(),
              fixed(tolerance).c_str());
  std::printf("   d      = (c - eye) . Out = %s\n", fixed(d).c_str());
  std::printf("   t - r  = %s\n", fixed(tolerance - r).c_str());
  std::printf("   => %s (kept iff d > t - r)\n",
              kept ? "kept: some of the sphere is beyond the plane"
                   : "culled: the whole sphere is behind the plane");
  std::printf("   the centre as a point: d %s t => %s\n",
              centreKept ? ">" : "<=", centreKept ? "kept" : "culled");
  if (kept != centreKept)
    std::printf(
        "   so the radius decides: the sphere straddles the plane at distance t, and the point\n"
        "   test alone would have culled an object that is partly in view.\n");
}

}  // namespace lookout::app
