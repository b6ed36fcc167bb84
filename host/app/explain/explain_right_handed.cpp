#include "app/explain/explain_right_handed.h"

#include "app/explain/explain_print.h"

#include <cstdio>
#include <string>

namespace lookout::app {
namespace {

// Out in the right-handed R: minus row 3 (Back).
glm::dvec3 outOf(const glm::dmat4& R) {
  return -out(R);
}

glm::dmat4 rightHandedRotation(const Move& m) {
  const Handedness h = Handedness::Right;
  return m.kind == Move::Yaw     ? rotY(m.amount, h)
         : m.kind == Move::Pitch ? rotX(m.amount, h)
                                 : rotZ(m.amount, h);
}

void printLookAt(const CameraSetup& s, const glm::dmat4& R) {
  const Camera& lh = s.initial;
  std::printf(
      "\n1. Building a Rotation Matrix, right-handed: Right = Out^ x Up^, rows Right, Up, "
      "Back\n");
  std::printf("   Out^  = %s   (as left-handed)\n", vec(out(lh.R)).c_str());
  std::printf("   Up^   = %s   row 2 of R (as left-handed)\n", vec(up(R)).c_str());
  std::printf("   Right = Out^ x Up^    = %s   row 1 of R (left-handed: Up^ x Out^ = %s)\n",
              vec(right(R)).c_str(), vec(right(lh.R)).c_str());
  std::printf("   Back  = -Out^         = %s   row 3 of R: the camera looks down -z\n",
              vec(out(R)).c_str());
  printMatrix("R", R);
  printMatrix("Tr = R T", transform(R, s.eye));
}

}  // namespace

void explainRightHanded(const CameraSetup& s, const std::optional<glm::dvec3>& point) {
  std::printf("lookout explain --right-handed: the same camera with right-handed matrices\n");
  std::printf("camera: eye %s, target %s, World Up %s\n", brief(s.eye).c_str(),
              brief(s.target).c_str(), brief(s.worldUp).c_str());
  const glm::dvec3 o = out(s.initial.R), u = up(s.initial.R);
  glm::dmat4 R = fromRows(glm::cross(o, u), u, -o);
  glm::dvec3 eye = s.eye;
  printLookAt(s, R);

  std::printf("\n2. Relative moves, in the order given, with the sines negated\n");
  if (s.moves.empty()) std::printf("   (none)\n");
  int step = 0;
  for (const Move& m : s.moves) {
    const std::string what = describe(m);
    if (isRotation(m.kind)) {
      static const char* const names[] = {"R_Yrot", "R_Xrot", "R_Zrot"};
      const glm::dmat4 Rrot = rightHandedRotation(m);
      std::printf("   %d. %s: R' = %s(%s) R, right-handed\n", ++step, what.c_str(), names[m.kind],
                  what.substr(what.find(' ') + 1).c_str());
      printMatrix(names[m.kind], Rrot, 6);
      R = Rrot * R;
      printMatrix("R'", R, 6);
    } else {
      const glm::dvec3 axis = m.kind == Move::Forward  ? outOf(R)
                              : m.kind == Move::Strafe ? right(R)
                                                       : up(R);
      eye += m.amount * axis;
      std::printf("   %d. %s: eye += %s %s\n", ++step, what.c_str(), fixed(m.amount).c_str(),
                  m.kind == Move::Forward  ? "Out (= -Back)"
                  : m.kind == Move::Strafe ? "Right"
                                           : "Up");
    }
    std::printf("      Out = %s, Up = %s, Right = %s\n", vec(outOf(R)).c_str(), vec(up(R)).c_str(),
                vec(right(R)).c_str());
    printCameraState(R, eye, 6);
  }

  std::printf("\n3. The final camera, left-handed and right-handed\n");
  std::printf("   Out:   %s and %s\n", vec(out(s.final.R)).c_str(), vec(outOf(R)).c_str());
  std::printf("   Up:    %s and %s\n", vec(up(s.final.R)).c_str(), vec(up(R)).c_str());
  std::printf("   Right: %s and %s\n", vec(right(s.final.R)).c_str(), vec(right(R)).c_str());
  std::printf("   eye:   %s and %s\n", vec(s.final.eye).c_str(), vec(eye).c_str());
  if (point) {
    const glm::dvec3 lhView(transformOf(s.final) * glm::dvec4(*point, 1.0));
    const glm::dvec3 rhView(transform(R, eye) * glm::dvec4(*point, 1.0));
    const double d = signedDistance(*point, eye, outOf(R));
    std::printf("\n4. A point through Tr\n");
    std::printf("   p      = %s\n", vec(*point).c_str());
    std::printf("   p_view = Tr p = %s (left-handed: %s)\n", vec(rhView).c_str(),
                vec(lhView).c_str());
    std::printf("   d      = (p - eye) . Out = -z_view = %s => %s\n", fixed(d).c_str(),
                d > 0 ? "in front: kept" : "behind: culled");
  }
}

}  // namespace lookout::app
