// libFuzzer harnesses for every parser of user input, one binary each (FUZZ_TARGET picks the
// body, fuzz/CMakeLists.txt builds each): the text point and sphere files, PLY, .f32, LAS, PCD, OBJ
// (through Assimp, as a file named .obj, then lookout's placing of the meshes), camera paths
// (parsed, then each step applied to a camera), camera files (render --camera, with the view
// matrix reader they share) and the command line's value parsers. An input
// may be refused only with the error type the parser documents; anything else escaping, a
// crash, a sanitizer report or a leak is a finding.
#include "app/cli/camera_options.h"
#include "app/cli/usage_error.h"
#include "app/cli/view_options.h"
#include "io/camera_json.h"
#include "math/rotation.h"
#include "scene/camera_path.h"
#include "scene/mesh_file.h"
#include "scene/meshes.h"
#include "scene/point_file.h"
#include "scene/point_reader.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace {

using namespace lookout;

[[maybe_unused]] void points(std::string_view text, std::span<const std::byte> bytes) {
  try {
    (void)scene::parsePointText(text, "fuzz");
  } catch (const scene::PointFileError&) {
  }
  try {
    (void)scene::parseSphereText(text, "fuzz");
  } catch (const scene::PointFileError&) {
  }
  (void)bytes;
}

[[maybe_unused]] void ply(std::string_view, std::span<const std::byte> bytes) {
  try {
    (void)scene::parsePly(bytes, "fuzz");
  } catch (const scene::PointFileError&) {
  }
}

[[maybe_unused]] void f32(std::string_view, std::span<const std::byte> bytes) {
  try {
    (void)scene::parseF32(bytes, "fuzz");
  } catch (const scene::PointFileError&) {
  }
}

// LAS through the chunked reader, every chunk read (small chunks: the chunk seams too).
[[maybe_unused]] void las(std::string_view, std::span<const std::byte> bytes) {
  try {
    scene::PointReader r =
        scene::PointReader::fromMemory(bytes, "fuzz.las", scene::PointFileFormat::Las);
    for (scene::PointChunk c; r.next(c, 7);) {
    }
  } catch (const scene::PointFileError&) {
  }
}

// PCD through the chunked reader, as LAS.
[[maybe_unused]] void pcd(std::string_view, std::span<const std::byte> bytes) {
  try {
    scene::PointReader r =
        scene::PointReader::fromMemory(bytes, "fuzz.pcd", scene::PointFileFormat::Pcd);
    for (scene::PointChunk c; r.next(c, 7);) {
    }
  } catch (const scene::PointFileError&) {
  }
}

[[maybe_unused]] void obj(std::string_view, std::span<const std::byte> bytes) {
  scene::MeshLibrary library;
  try {
    const scene::MeshFileData data = scene::readMeshMemory(bytes, "obj", "fuzz.obj");
    (void)scene::addMeshParts(library, data, "fuzz.obj", false);
  } catch (const std::runtime_error&) {  // readMeshFile's and addMeshParts' documented refusal
  }
}

[[maybe_unused]] void cameraPath(std::string_view text, std::span<const std::byte>) {
  std::vector<scene::PathStep> steps;
  try {
    steps = scene::parseCameraPath(text, "fuzz");
  } catch (const scene::CameraPathError&) {
    return;
  }
  Camera c = makeCamera({-1, 0, 1}, {-2, 0, 2}, {0, 1, 0});
  for (const scene::PathStep& step : steps) {  // each once: frames N would only repeat it
    try {
      scene::applyStep(c, step);
    } catch (const MathError&) {
    }
  }
}

// A camera file (--camera), then the text as --view-matrix's 16 numbers read by the same check.
[[maybe_unused]] void cameraJson(std::string_view text, std::span<const std::byte>) {
  try {
    const io::CameraRecord c = io::parseCameraJson(text);
    (void)io::cameraJson(c);                // what was accepted can be written back
  } catch (const std::invalid_argument&) {  // parseCameraJson's documented refusal
  }
}

// The text as command-line words (split on spaces), given to a subcommand with the camera and
// image options, then the camera built and the image settings checked, as `render` does.
[[maybe_unused]] void cliValues(std::string_view text, std::span<const std::byte>) {
  std::vector<std::string> words;
  for (size_t start = 0; start <= text.size() && words.size() < 24;) {
    size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    if (end > start) words.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::reverse(words.begin(), words.end());  // CLI::App::parse takes them last first
  CLI::App app;
  app::CameraArgs camera;
  app::ViewArgs view;
  app::addCameraOptions(app, camera);
  app.add_option("--size", view.size);
  app.add_option("--fov", view.fovDegrees);
  app.add_option("--background", view.background)->check(app::backgroundCheck());
  try {
    app.parse(words);
    (void)app::buildCamera(app, camera);
    (void)app::viewSettings(view);
  } catch (const CLI::ParseError&) {
  } catch (const app::UsageError&) {
  }
  try {
    (void)app::parseVec3("--eye", std::string(text));
  } catch (const CLI::ValidationError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  FUZZ_TARGET(text, bytes);
  return 0;
}
