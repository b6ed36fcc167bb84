// The trace's directory, camera and images; the buffers are in trace_buffers.cpp.
#include "app/trace/trace.h"

#include "app/cli/axes_options.h"

#include "io/atomic_file.h"
#include "io/json_out.h"
#include "io/png_write.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace lookout::app {
namespace {

io::Json vec3(const glm::dvec3& v) {
  return io::Json::array({v.x, v.y, v.z});
}

io::Json vec4f(const glm::vec4& v) {
  return io::Json::array({v.x, v.y, v.z, v.w});
}

// Rows, as the article writes matrices (GLM stores columns).
io::Json rows(const glm::dmat4& M) {
  io::Json r = io::Json::array();
  const auto z = [](double v) { return v == 0 ? 0.0 : v; };  // no -0 in the file
  for (int i = 0; i < 4; ++i)
    r.push_back(io::Json::array({z(M[0][i]), z(M[1][i]), z(M[2][i]), z(M[3][i])}));
  return r;
}

io::Json cameraJson(const Camera& c) {
  return {{"eye", vec3(c.eye)},
          {"R", rows(c.R)},
          {"T", rows(translation(-c.eye))},
          {"Tr", rows(transformOf(c))}};
}

// The matrix a move applies: the article's axis rotation, or for a motion the translation of
// the eye (T changes by its inverse).
io::Json moveMatrix(const Move& m) {
  switch (m.kind) {
    case Move::Yaw:
      return rows(rotY(m.amount));
    case Move::Pitch:
      return rows(rotX(m.amount));
    case Move::Roll:
      return rows(rotZ(m.amount));
    default:
      return nullptr;
  }
}

}  // namespace

void prepareTraceDir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent =
      fs::path(dir).parent_path().empty() ? fs::path(".") : fs::path(dir).parent_path();
  fs::create_directories(parent, ec);
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("--trace: cannot make the directory '" + dir + "': " + why);
  };
  if (!fs::is_directory(parent, ec))
    throw fail(ec ? ec.message() : "'" + parent.string() + "' is not a directory");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw fail("it is not a directory");
  if (::access(parent.c_str(), W_OK) != 0) throw fail("'" + parent.string() + "' is not writable");
}

TraceOutput::TraceOutput(const std::string& dir)
    : final_(dir), staging_(io::tempPathFor(dir, long(::getpid()))) {
  prepareTraceDir(dir);
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);  // a dead process with this pid may have left one
  if (!std::filesystem::create_directory(staging_, ec))
    throw std::runtime_error("--trace: cannot make the directory '" + staging_ +
                             "': " + (ec ? ec.message() : std::string("it exists")));
}

TraceOutput::~TraceOutput() {
  std::error_code ec;
  if (!committed_) std::filesystem::remove_all(staging_, ec);
}

void TraceOutput::commit() {
  namespace fs = std::filesystem;
  // An absent or empty DIR is replaced whole; one with files (an earlier trace, or the user's)
  // takes the new files by name, each replacing its namesake, and keeps the rest.
  if (std::rename(staging_.c_str(), final_.c_str()) != 0) {
    if (errno != ENOTEMPTY && errno != EEXIST)
      throw std::runtime_error("--trace: cannot rename '" + staging_ + "' to '" + final_ +
                               "': " + std::strerror(errno));
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) {
      const fs::path to = fs::path(final_) / e.path().filename();
      if (std::rename(e.path().c_str(), to.c_str()) != 0)
        throw std::runtime_error("--trace: cannot rename '" + e.path().string() + "' to '" +
                                 to.string() + "': " + std::strerror(errno));
    }
    fs::remove_all(staging_, ec);
  }
  committed_ = true;
}

void writeTraceCamera(const std::string& dir, const CameraSetup& setup, const Camera& camera,
                      const gpu::CullParams& params) {
  // The cameras in the file's coordinates, as the options gave them; "gpu" is what the shader
  // reads, in the world.
  const scene::FileAxes& axes = setup.axes;
  const auto file = [&](const Camera& c) { return cameraJson(fileCamera(c, axes)); };
  io::Json j = io::Json::object();
  j["eye"] = vec3(scene::fromWorld(axes, setup.eye));
  j["target"] = vec3(scene::fromWorld(axes, setup.target));
  j["world_up"] = vec3(scene::fromWorld(axes, setup.worldUp));
  j["fallback_axis"] = setup.initial.fallbackAxis
                           ? vec3(scene::fromWorld(axes, *setup.initial.fallbackAxis))
                           : io::Json(nullptr);
  j["lookat"] = file(setup.initial);
  io::Json moves = io::Json::array();
  Camera c = setup.initial;
  for (const Move& m : setup.moves) {
    applyMove(c, m);
    io::Json step = file(c);
    step["move"] = describe(m);
    step["matrix"] = moveMatrix(m);
    moves.push_back(step);
  }
  j["moves"] = moves;
  // The frame's camera: after the moves (a path's frame has its own), or where --fit put it.
  j["frame"] = file(camera);
  j["fitted"] = camera.eye != setup.final.eye || camera.R != setup.final.R;
  io::Json sides = io::Json::array();
  for (const glm::vec4& s : params.sides) sides.push_back(vec4f(s));
  io::Json tr = io::Json::array();
  for (int i = 0; i < 4; ++i)
    tr.push_back(
        io::Json::array({params.Tr[0][i], params.Tr[1][i], params.Tr[2][i], params.Tr[3][i]}));
  j["gpu"] = {{"Tr", tr},
              {"eye", vec4f(params.eye)},
              {"Out_and_t", vec4f(params.Out)},
              {"mode", params.cullMode == gpu::kCullModeFrustum ? "frustum" : "behind"},
              {"far", params.farPlane.x},
              {"sides", sides}};
  io::writeJsonFile(dir + "/camera.json", j);
}

void writeTraceImage(const std::string& dir, const std::string& name, std::span<const uint8_t> rgba,
                     uint32_t width, uint32_t height) {
  io::writePng(dir + "/" + name, rgba, width, height);
}

}  // namespace lookout::app
