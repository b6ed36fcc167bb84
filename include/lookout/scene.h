// What is drawn: points (with optional colours) from memory, or a file of any format the
// command-line tool reads (PLY, LAS, PCD, XYZ/CSV/TXT, .f32, and meshes: OBJ, glTF, STL, ...).
// A Scene is immutable and cheap to copy (copies share the data); a Renderer uploads it once and
// draws it again from any camera without uploading it again.
#pragma once

#include "lookout/camera.h"
#include "lookout/export.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lookout {
// v1: the API's version in every mangled name (and apart from lookout's internal types).
inline namespace v1 {

class LOOKOUT_API Scene {
 public:
  // xyz: three coordinates per point, in lookout's world (left-handed, y up). colors: empty
  // (drawn with the depth ramp) or `channels` (3 RGB or 4 RGBA) bytes per point, sRGB as a PNG
  // stores them; alpha is not drawn. Throws Error (Usage) for no points, a size that is not 3 per
  // point, colours that are not `channels` per point, or a coordinate that is NaN or infinite
  // (naming the point).
  static Scene fromPoints(std::span<const float> xyz, std::span<const uint8_t> colors = {},
                          int channels = 3);
  static Scene fromPoints(std::span<const double> xyz, std::span<const uint8_t> colors = {},
                          int channels = 3);
  // A file, read whole, its axes mapped into the world as the command-line tool does by
  // default (LAS and text right-handed z up, PLY right-handed y up, ...; a file that states its
  // axes is read so). Coloured with the file's colours where it has them, else the depth ramp.
  // Throws Error with the tool's message (the line or byte of a malformed file).
  static Scene read(const std::string& path);

  size_t pointCount() const;
  size_t objectCount() const;  // the meshes of a mesh file (drawn as objects with the points)
  // Three per point, in the world, relative to origin() (0 unless the file's coordinates are
  // large: docs/conventions.md, "Large coordinates"). Cameras are in these coordinates.
  std::vector<float> positions() const;
  Vec3 origin() const;
  std::vector<uint8_t> colors() const;          // four (RGBA) per point, or empty: the depth ramp
  std::vector<float> intensity() const;         // one per point, or empty (LAS, PCD, PLY, ...)
  std::vector<uint8_t> classification() const;  // one per point, or empty (LAS classes)
  std::string format() const;                   // "PLY binary_little_endian", "memory", ...

  struct Impl;  // the library's (host/api/)
  const std::shared_ptr<const Impl>& impl() const { return impl_; }

 private:
  explicit Scene(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace v1
}  // namespace lookout
