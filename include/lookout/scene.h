// What is drawn: points (with optional colours, intensity, class) from memory, or a file of any
// format the command-line tool reads (PLY, LAS, PCD, XYZ/CSV/TXT, .f32, and meshes: OBJ, glTF, STL,
// ...). A Scene is immutable and cheap to copy (copies share the data); a Renderer uploads it once
// and draws it again from any camera without uploading it again.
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

// How points from memory are coloured: as the command line's --color.
enum class ColorBy {
  Auto,       // their colours where given, else the depth ramp
  Colors,     // their colours (--color file)
  Depth,      // the depth ramp along Out (--color depth)
  Intensity,  // grey from the 1st to the 99th percentile of the intensity (--color intensity)
  Class,      // a colour per ASPRS LAS class (--color class)
};

// What points from memory carry beside their positions: each empty, or one entry per point.
struct PointAttributes {
  // `channels` (3 RGB or 4 RGBA) bytes per point, sRGB as a PNG stores them; alpha is not drawn.
  std::span<const uint8_t> colors;
  int channels = 3;
  std::span<const float> intensity;
  std::span<const uint8_t> classification;  // ASPRS LAS classes
  ColorBy colorBy = ColorBy::Auto;
};

// A file's axes (the command line's --up, --handedness): empty, the file's own (what it states,
// else its format's default; docs/conventions.md, "A file's axes").
struct ReadOptions {
  std::string up;          // "x", "y", "z", "-x", "-y" or "-z": the file's axis that is up
  std::string handedness;  // "left" or "right"
};

class LOOKOUT_API Scene {
 public:
  // xyz: three coordinates per point, in lookout's world (left-handed, y up). Copies the arrays
  // (as given: 12 or 24 bytes a point); the caller's may go once this returns. Throws Error
  // (Usage) for no points, a size that is not 3 per point, attributes that are not one per point,
  // a colorBy whose attribute is missing, or a coordinate that is NaN, infinite or beyond float's
  // range (naming the point).
  static Scene fromPoints(std::span<const float> xyz, const PointAttributes& attributes = {});
  static Scene fromPoints(std::span<const double> xyz, const PointAttributes& attributes = {});
  // The same without a copy: the Scene reads the caller's arrays where they are, once here (the
  // checks and the bounds) and once in each Renderer's upload, which converts them straight into
  // the GPU's buffer. The arrays must stay valid and unchanged while the Scene or a copy of it
  // lives: the Scene holds `keepAlive` (whatever owns them; may be null) until its last copy
  // goes. Only Intensity and Class colours are made on the host (4 bytes a point).
  static Scene viewPoints(std::span<const float> xyz, const PointAttributes& attributes,
                          std::shared_ptr<const void> keepAlive);
  static Scene viewPoints(std::span<const double> xyz, const PointAttributes& attributes,
                          std::shared_ptr<const void> keepAlive);
  // A file, read whole, its axes mapped into the world as the command-line tool does: by
  // `options`, else by default (LAS and text right-handed z up, PLY right-handed y up, ...; a
  // file that states its axes is read so). Coloured with the file's colours where it has them,
  // else the depth ramp. Throws Error with the tool's message (the line or byte of a malformed
  // file; Usage for a bad up or handedness).
  static Scene read(const std::string& path, const ReadOptions& options = {});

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
