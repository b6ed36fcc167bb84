#include "io/camera_json.h"

#include "math/view_matrix.h"

#include <cmath>
#include <stdexcept>

namespace lookout::io {

namespace {

Json vec(const glm::dvec3& v) {
  return Json::array({v.x, v.y, v.z});
}

// The value as the message quotes it: its JSON, cut short.
std::string quoted(const Json& j) {
  std::string text = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

[[noreturn]] void refuse(const std::string& field, const std::string& why) {
  throw std::invalid_argument("field '" + field + "': " + why);
}

const Json& member(const Json& j, const char* field) {
  const auto it = j.find(field);
  if (it == j.end()) refuse(field, "missing");
  return *it;
}

double number(const Json& v, const std::string& field) {
  if (!v.is_number()) refuse(field, "expected a number, got " + quoted(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) refuse(field, "expected a finite number, got " + quoted(v));
  return d;
}

double numberField(const Json& j, const char* field) {
  return number(member(j, field), std::string(field));
}

glm::dvec3 vec3(const Json& j, const char* field) {
  const Json& v = member(j, field);
  if (!v.is_array() || v.size() != 3) refuse(field, "expected [x, y, z], got " + quoted(v));
  glm::dvec3 r;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) refuse(field, "expected [x, y, z] of numbers, got " + quoted(v));
    r[i] = number(v[i], std::string(field));
  }
  return r;
}

glm::dmat4 matrix(const Json& j, const char* field) {
  const Json& v = member(j, field);
  const auto bad = [&] { refuse(field, "expected 4 rows of 4 numbers, got " + quoted(v)); };
  if (!v.is_array() || v.size() != 4) bad();
  std::array<double, 16> m{};
  for (int i = 0; i < 4; ++i) {
    if (!v[i].is_array() || v[i].size() != 4) bad();
    for (int k = 0; k < 4; ++k) {
      if (!v[i][k].is_number()) bad();
      m[4 * i + k] = number(v[i][k], std::string(field));
    }
  }
  return matrixFromRows(m);
}

std::string string(const Json& j, const char* field) {
  const Json& v = member(j, field);
  if (!v.is_string()) refuse(field, "expected a string, got " + quoted(v));
  return v.get<std::string>();
}

void readSize(const Json& j, CameraRecord& c) {
  const Json& v = member(j, "size");
  const auto ok = [](const Json& n) {
    return n.is_number_integer() && n.get<int64_t>() >= 1 && n.get<int64_t>() <= 16384;
  };
  if (!v.is_array() || v.size() != 2 || !ok(v[0]) || !ok(v[1]))
    refuse("size", "expected [width, height], whole numbers 1..16384, got " + quoted(v));
  c.width = uint32_t(v[0].get<int64_t>());
  c.height = uint32_t(v[1].get<int64_t>());
}

void readProjection(const Json& j, CameraRecord& c) {
  const std::string kind = string(j, "projection");
  if (kind == "perspective") {
    c.fovDegrees = numberField(j, "fov_degrees");
    if (!(c.fovDegrees > 0 && c.fovDegrees < 180))
      refuse("fov_degrees", "expected degrees in (0, 180), got " + quoted(j["fov_degrees"]));
  } else if (kind == "orthographic") {
    c.ortho = true;
    c.orthoWidth = numberField(j, "ortho_width");
    if (!(c.orthoWidth > 0))
      refuse("ortho_width", "expected a width > 0, got " + quoted(j["ortho_width"]));
  } else {
    refuse("projection",
           "expected \"perspective\" or \"orthographic\", got " + quoted(j["projection"]));
  }
  c.nearPlane = numberField(j, "near");
  c.farPlane = numberField(j, "far");
  // The draw keeps them in float: a value that float cannot hold is out of range too.
  if (!(c.nearPlane > 0 && c.farPlane > c.nearPlane && c.farPlane < 3.4e38))
    refuse("near",
           "expected 0 < near < far, got near " + quoted(j["near"]) + ", far " + quoted(j["far"]));
}

// R from the rows, checked as a rotation; Tr checked against R and the eye.
// Right's row negated: a camera of det -1 (a right-handed file's) checked as the rotation it
// mirrors.
void negateRight(glm::dmat4& m) {
  for (int k = 0; k < 4; ++k) m[k][0] = -m[k][0];
}

void readPose(const Json& j, CameraRecord& c, double det) {
  c.eye = vec3(j, "eye");
  c.R = fromRows(vec3(j, "right"), vec3(j, "up"), vec3(j, "out"));
  if (det < 0) negateRight(c.R);
  c.worldUp = vec3(j, "world_up");
  if (c.worldUp == glm::dvec3(0.0)) refuse("world_up", "is zero");
  const RotationCheck check = checkRotation(c.R, kCameraFileTolerance);
  if (!check.ok) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "right, up, out are not the rows of a rotation: max | |row|^2 - 1 | %.3g, "
                  "max |row.row| %.3g, det %.9g (tolerance %.0e)",
                  check.maxNormError, check.maxDot, det < 0 ? -check.det : check.det,
                  kCameraFileTolerance);
    refuse("right/up/out", buf);
  }
  glm::dmat4 Tr = matrix(j, "Tr");
  if (det < 0) negateRight(Tr);
  Pose pose;
  try {
    pose = poseFromTr(Tr, kCameraFileTolerance);
  } catch (const MathError& e) {
    refuse("Tr", e.what());
  }
  for (int i = 0; i < 3; ++i)
    if (glm::length(glm::dvec3(glm::row(pose.R, i)) - glm::dvec3(glm::row(c.R, i))) >
        kCameraFileTolerance)
      refuse("Tr", "its rows do not match right, up, out (row " + std::to_string(i) + ")");
  const double scale = std::max(1.0, glm::length(c.eye));
  if (!(glm::length(pose.eye - c.eye) <= kCameraFileTolerance * scale))
    refuse("Tr", "its translation puts the eye at " + vecText(pose.eye) + ", not at 'eye' " +
                     vecText(c.eye));
  if (det < 0) negateRight(c.R);
}

}  // namespace

Json cameraJson(const CameraRecord& c) {
  Json j = Json::object();
  j["format"] = kCameraFormat;
  j["eye"] = vec(c.eye);
  j["right"] = vec(right(c.R));
  j["up"] = vec(up(c.R));
  j["out"] = vec(out(c.R));
  j["world_up"] = vec(c.worldUp);
  const glm::dmat4 Tr = transform(c.R, c.eye);
  Json rows = Json::array();
  for (int i = 0; i < 4; ++i) {
    const glm::dvec4 r = glm::row(Tr, i);
    rows.push_back(Json::array({r.x, r.y, r.z, r.w}));
  }
  j["Tr"] = rows;
  j["projection"] = c.ortho ? "orthographic" : "perspective";
  if (c.ortho)
    j["ortho_width"] = c.orthoWidth;
  else
    j["fov_degrees"] = c.fovDegrees;
  j["near"] = c.nearPlane;
  j["far"] = c.farPlane;
  j["size"] = Json::array({c.width, c.height});
  return j;
}

namespace {

// A camera file nests two levels (Tr's rows); the JSON library parses, copies, prints and frees a
// value recursively, so a deeply nested one would overflow the stack before any field is read.
constexpr int kMaxNesting = 16;

// Refuses text nested deeper than kMaxNesting, before the parser sees it ('[' and '{' inside
// strings do not count).
void checkNesting(std::string_view text) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting)
        throw std::invalid_argument("not a camera file: nested deeper than " +
                                    std::to_string(kMaxNesting) + " levels at byte " +
                                    std::to_string(i));
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

CameraRecord parseCameraJson(std::string_view text, double det) {
  checkNesting(text);
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
    // or, for a number a double cannot hold, "[json.exception.out_of_range.406] number overflow
    // parsing '1e999'": the text after the bracket.
    const std::string what = e.what();
    const auto close = what.find("] ");
    throw std::invalid_argument("not JSON: " +
                                (close == std::string::npos ? what : what.substr(close + 2)));
  }
  if (!j.is_object()) throw std::invalid_argument("expected a JSON object, got " + quoted(j));
  const std::string format = string(j, "format");
  if (format != kCameraFormat)
    refuse("format", std::string("expected \"") + kCameraFormat + "\", got " + quoted(j["format"]));
  CameraRecord c;
  readPose(j, c, det);
  readProjection(j, c);
  readSize(j, c);
  return c;
}

}  // namespace lookout::io
