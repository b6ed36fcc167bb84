// The camera path format (camera_path.h): a line-by-line parser with no state beyond the
// previous command, and the step applied to a camera with the command-line moves' applyMove.
#include "scene/camera_path.h"

#include "io/read_input.h"
#include "scene/parse_fields.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>

namespace lookout::scene {
namespace {

// The move a command word names ("yaw" ... "rise"), or nullopt.
std::optional<Move::Kind> moveKindOf(const std::string& word) {
  for (int k = 0; k < kMoveKinds; ++k)
    if (word == moveName(Move::Kind(k))) return Move::Kind(k);
  return std::nullopt;
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The words of one line, with the comment gone and "1, 2 ,3" joined to "1,2,3" (spaces beside a
// comma belong to the vector, not between arguments).
std::vector<std::string> wordsOf(std::string_view line) {
  if (const size_t hash = line.find('#'); hash != std::string_view::npos)
    line = line.substr(0, hash);
  std::string joined;
  for (size_t i = 0; i < line.size(); ++i) {
    if (isBlank(line[i])) {
      size_t j = i;
      while (j < line.size() && isBlank(line[j])) ++j;
      const bool besideComma =
          (!joined.empty() && joined.back() == ',') || (j < line.size() && line[j] == ',');
      if (!besideComma && !joined.empty() && j < line.size()) joined += ' ';
      i = j - 1;
    } else {
      joined += line[i];
    }
  }
  std::vector<std::string> words;
  std::istringstream in(joined);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// A whole word as one number (strtod's syntax), or nullopt.
std::optional<double> number(const std::string& word) {
  if (word.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end != word.c_str() + word.size()) return std::nullopt;
  return v;
}

// One line of a path, as its commands read their arguments: an error names "FILE:LINE".
struct PathLine {
  const std::string& file;
  size_t line;                     // 1-based
  std::vector<std::string> words;  // words[0] the command

  const std::string& command() const { return words[0]; }
  size_t args() const { return words.size() - 1; }

  CameraPathError fail(const std::string& reason) const {
    return CameraPathError(file + ":" + std::to_string(line) + ": " + reason);
  }
  void wantArgs(size_t n, const char* usage) const {
    if (args() != n)
      throw fail(command() + ": expected " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                 " ('" + usage + "'), got " + std::to_string(args()));
  }
  double finite(const std::string& word, const char* what) const {
    const auto v = number(word);
    if (!v)
      throw fail(command() + ": " + what + " " + parse::quoteValue(word) + " is not a number");
    if (!std::isfinite(*v))
      throw fail(command() + ": " + what + " " + parse::quoteValue(word) + " is not finite");
    return *v;
  }
  glm::dvec3 vec3(const std::string& word, const char* what) const {
    glm::dvec3 v(0.0);
    size_t from = 0;
    for (int i = 0; i < 3; ++i) {
      const size_t comma = word.find(',', from);
      if ((i == 2) != (comma == std::string::npos))
        throw fail(command() + ": " + what + " expected x,y,z, got " + parse::quoteValue(word));
      v[i] = finite(word.substr(from, i == 2 ? std::string::npos : comma - from), what);
      from = comma + 1;
    }
    return v;
  }
};

// "frames N": the previous step again, N times.
PathStep repeatStep(const PathLine& l, const std::vector<PathStep>& steps) {
  l.wantArgs(1, "frames N");
  if (steps.empty()) throw l.fail("frames: no previous command to repeat");
  const auto n = number(l.words[1]);
  if (!n || !std::isfinite(*n) || *n != std::floor(*n))
    throw l.fail("frames: N '" + l.words[1] + "' is not a whole number");
  if (!(*n >= 1 && *n <= kMaxPathRepeat))
    throw l.fail("frames: N " + l.words[1] + " is out of range 1.." +
                 std::to_string(kMaxPathRepeat));
  PathStep repeat = steps.back();
  repeat.frames = uint32_t(*n);
  repeat.line = l.line;
  return repeat;
}

// "lookat e t", or one of the command-line moves: one frame.
PathStep commandStep(const PathLine& l) {
  const std::optional<Move::Kind> kind = moveKindOf(l.command());
  if (l.command() != "lookat" && !kind)
    throw l.fail("unknown command " + parse::quoteValue(l.command()) +
                 " (expected lookat, yaw, pitch, roll, forward, strafe, rise or frames)");
  PathStep step;
  step.lookAt = !kind;
  step.line = l.line;
  if (step.lookAt) {
    l.wantArgs(2, "lookat ex,ey,ez tx,ty,tz");
    step.eye = l.vec3(l.words[1], "eye");
    step.target = l.vec3(l.words[2], "target");
    if (step.eye == step.target) throw l.fail("lookat: eye equals target (no line of sight)");
  } else {
    const bool rotation = isRotation(*kind);
    l.wantArgs(1, rotation ? "D degrees" : "N units");
    step.move = moveFrom(*kind, l.finite(l.words[1], rotation ? "angle" : "distance"));
  }
  return step;
}

}  // namespace

std::vector<PathStep> parseCameraPath(std::string_view text, const std::string& nameForErrors) {
  std::vector<PathStep> steps;
  uint64_t total = 0;  // frames so far
  size_t lineNo = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNo;
    if (lineNo == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);  // UTF-8 BOM

    const PathLine l{nameForErrors, lineNo, wordsOf(line)};
    if (l.words.empty()) {
      if (end == text.size()) break;
      continue;
    }
    steps.push_back(l.command() == "frames" ? repeatStep(l, steps) : commandStep(l));
    total += steps.back().frames;
    if (total > kMaxPathFrames)
      throw l.fail("the path reaches " + std::to_string(total) +
                   " frames here; one run renders at most " + std::to_string(kMaxPathFrames) +
                   " (split the path)");
  }
  if (steps.empty()) throw CameraPathError(nameForErrors + ": no commands (nothing to render)");
  return steps;
}

std::vector<PathStep> loadCameraPath(const std::string& path) {
  try {
    return parseCameraPath(io::readInput(path).text(), path);
  } catch (const io::InputError& e) {
    throw CameraPathError(e.what());
  }
}

uint64_t frameCount(const std::vector<PathStep>& steps) {
  uint64_t n = 0;
  for (const PathStep& s : steps) n += s.frames;
  return n;
}

void applyStep(Camera& camera, const PathStep& step) {
  if (!step.lookAt) {
    applyMove(camera, step.move);
    return;
  }
  Camera next = makeCamera(step.eye, step.target, camera.worldUp);
  next.reorthonormalizeEvery = camera.reorthonormalizeEvery;
  camera = next;
}

std::string describe(const PathStep& step) {
  if (!step.lookAt) return describe(step.move);
  char buf[160];
  std::snprintf(buf, sizeof buf, "lookat (%.9g, %.9g, %.9g) -> (%.9g, %.9g, %.9g)", step.eye.x,
                step.eye.y, step.eye.z, step.target.x, step.target.y, step.target.z);
  return buf;
}

}  // namespace lookout::scene
