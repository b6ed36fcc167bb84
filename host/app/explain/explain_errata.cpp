#include "app/explain/explain_errata.h"

#include <cstdio>

namespace lookout::app {

const std::vector<Erratum>& articleErrata() {
  static const std::vector<Erratum> list = {
      {"typo",
       "An Example",
       {"Right's component lines mix indices: Right_x = Up_x Out_x - Up_x Out_x, and so on (the",
        "z line even gives -1/sqrt(2)). Right = Up x Out = (Up_y Out_z - Up_z Out_y,",
        "Up_z Out_x - Up_x Out_z, Up_x Out_y - Up_y Out_x), as its \"Row 1\" section has it; the",
        "Right it states, (1/sqrt(2), 0, 1/sqrt(2)), is right."}},
      {"typo",
       "An Example",
       {"\"We are now at (-1,0,1), looking at (-2,0,1)\": the target is (-2, 0, 2)."}},
      {"typo",
       "An Example, Figure 11",
       {"The verified point is printed as (2, sqrt(2), 2); its arithmetic and the geometry use",
        "(-2, sqrt(2), 2), which Tr maps to (0, 0, 2)."}},
      {"typo",
       "An Optimization",
       {"In (x - T14) R31 + (y - T24) R32 + (z - T34) R33, T14, T24 and T34 must be the eye,",
        "i.e. minus the last column of T, which holds -eye. lookout computes d = (p - eye) . "
        "Out."}},
      {"typo",
       "Building a Rotation Matrix: Row 2",
       {"d = ||Out|| cos(theta) = Out . Up: it is Out . Up_w, as the next line computes it."}},
      {"sign",
       "Relative Motion",
       {"\"multiply each one by n, and add it\" to T: T = [.. X + n R31 ..]. But T holds -eye "
        "(\"the",
        "negative values of the point of view\"), so X + n R31 moves the eye by -n Out: backwards.",
        "lookout moves the eye, eye += n Out (T's column becomes X - n R31); strafe and rise "
        "alike."}},
      {"letters",
       "Other Ways to Build a Rotation Matrix",
       {"\"theta, phi and psi are the rotations around the X, Y and Z axes\", but the matrices it",
        "prints use phi in R_Xrot, theta in R_Yrot and a second phi, which it calls psi, in "
        "R_Zrot.",
        "lookout follows the matrices: rotX(phi) (pitch), rotY(theta) (yaw), rotZ(psi) (roll)."}},
      {"sign",
       "Relative Rotation",
       {"\"you want to look to the right ... multiply by R_Yrot\": with R_Yrot as printed, a",
        "positive angle turns Out toward -Right. lookout's positive yaw turns left; looking to",
        "the right is a negative yaw."}},
      {"words",
       "Relative Rotation",
       {"\"The combined information is held in the translation matrix Tr\": Tr is the transform",
        "matrix (its name in the review at the start); T is the translation matrix."}},
      {"words",
       "An Optimization",
       {"\"Out . P gives you a magnitude as well as a vector\": a dot product is one number, no",
        "vector. Its sign says in front or behind, and, Out being unit, its value is the",
        "distance along Out, which is why the tolerance may be a distance (a radius, the near",
        "plane). P is the vector from the eye to the point, p - eye, not the point."}},
      {"words",
       "A Review of 3D Graphics Matrices",
       {"\"pre- or post- multiplied (changing between a right-handed system and a left-handed",
        "system)\": multiplying on the other side (row vectors instead of columns) transposes",
        "the matrices; it does not change the handedness. The handedness is the order of the",
        "cross product for Right (Up x Out here, Out x Up in explain --right-handed)."}},
      {"words",
       "Rotation Matrix Conventions, An Example",
       {"\"the first row of the rotation vector\" is the rotation matrix's first row; Figure",
        "11's Tr [-2 sqrt(2) 2 1] multiplies a column vector written as a row."}},
      {"words",
       "Other Ways to Build a Rotation Matrix",
       {"\"these are the rotation matrices for a left handed system ... Change the signs of all",
        "the sine terms to change the handedness\": negating the sines gives R(-theta), the turn",
        "the other way about the same axis. The matrices are those of right-handed OpenGL and",
        "left-handed Direct3D alike; the Graphics Gems axis matrix, the right-hand rule, gives",
        "rotAxis((1,0,0), a) = rotX(a). What the handedness changes is how a turn looks: Y",
        "toward Z is counter-clockwise seen from +X in a right-handed drawing, clockwise in a",
        "left-handed one. explain --right-handed follows the article's rule to show its effect."}},
  };
  return list;
}

void printErrata() {
  std::printf("The article's errata: where lookout reads it otherwise than it is printed\n");
  int n = 0;
  for (const Erratum& e : articleErrata()) {
    std::printf("\n%2d. %s (%s)\n", ++n, e.section, e.kind);
    for (const char* line : e.text) std::printf("    %s\n", line);
  }
}

}  // namespace lookout::app
