// A file's axes: which of its axes is up and whether it is right- or left-handed, and the signed
// permutation that maps its coordinates into lookout's world (the article's: left-handed, y up,
// Right = Up x Out). docs/conventions.md ("A file's axes") has the formula and the defaults.
//
// The world's axes are the file's, picked and signed:
//   world x = the file's right axis   (+x; +y when x is up)
//   world y = the file's up axis      (--up, signed)
//   world z = the file's forward axis (up x right for a right-handed file, right x up for a
//                                      left-handed one: +y for z up, -z for y up right-handed)
// so a right-handed file gets one swap or negation (det -1): what its own tools show, never a
// mirror of it. Each world coordinate is one file coordinate, maybe negated: exact in float and
// in double.
#pragma once

#include "scene/default_scene.h"
#include "scene/meshes.h"
#include "scene/point_reader.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace lookout::scene {

struct FileAxes {
  int up = 1;      // the file's axis that is up: 0 x, 1 y, 2 z
  int upSign = 1;  // +1, or -1 for --up -x|-y|-z
  bool rightHanded = false;
  std::string source;  // why: "LAS", "stated in the file", "--up", ... ("" = the article's world)
};

// The article's world: the identity mapping (embedded scenes, files that state it).
inline FileAxes worldAxes() {
  return FileAxes{};
}
bool isIdentity(const FileAxes& a);

// "x", "-z", ... Throws std::invalid_argument naming --up for anything else.
void parseUp(const std::string& text, FileAxes& a);
// "left" or "right". Throws std::invalid_argument naming --handedness otherwise.
void parseHandedness(const std::string& text, FileAxes& a);

// The axes a file states in a header comment (PLY "comment axes: right-handed, z up", text
// "# axes: left-handed, y up"), read from its first 64 KiB; nullopt if it states none. lookout's
// own writers state them.
std::optional<FileAxes> statedAxes(const std::string& path);

// The default for a file: what it states, else its format's (LAS and text right-handed z up,
// PLY, OBJ and glTF right-handed y up, STL right-handed z up, .f32 the article's world).
FileAxes defaultAxes(const std::string& path);

// "right-handed, z up (LAS)"
std::string describe(const FileAxes& a);

// Rows: the world's x, y, z as file axes (each row one signed unit vector). File to world is
// p_world = M p_file; world to file is M^T (M is orthogonal).
glm::dmat3 fileToWorld(const FileAxes& a);
double determinant(const FileAxes& a);  // -1 for a right-handed file

glm::dvec3 toWorld(const FileAxes& a, const glm::dvec3& p);
glm::dvec3 fromWorld(const FileAxes& a, const glm::dvec3& p);
// The same for float points (w kept): each coordinate copied or negated, so exact.
glm::vec4 toWorld(const FileAxes& a, const glm::vec4& p);

// Points, origin and bounds of a scene read from a file, into the world (once, on load).
void toWorld(const FileAxes& a, PointScene& s);
// A chunk's points (file position - origin) into the world; its filePositions stay the file's.
void toWorld(const FileAxes& a, PointChunk& c);
// A box of file coordinates as the world's box (a negated axis swaps min and max).
Bounds toWorld(const FileAxes& a, const Bounds& b);
// One mesh of a library and its objects' spheres: vertices mapped, and where the mapping is a
// swap or a negation (det -1) each triangle's winding reversed, so its front stays its front.
void meshToWorld(const FileAxes& a, MeshLibrary& lib, uint32_t meshId);

}  // namespace lookout::scene
