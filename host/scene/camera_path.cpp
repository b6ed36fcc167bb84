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

    const std::vector<std::string> words = wordsOf(line);
    if (words.empty()) {
      if (end == text.size()) break;
      continue;
    }
    auto fail = [&](const std::string& reason) -> CameraPathError {
      return CameraPathError(nameForErrors + ":" + std::to_string(lineNo) + ": " + reason);
    };
    const std::string& command = words[0];
    const size_t args = words.size() - 1;
    auto wantArgs = [&](size_t n, const char* usage) {
      if (args != n)
        throw fail(command + ": expected " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                   " ('" + usage + "'), got " + std::to_string(args));
    };
    auto finite = [&](const std::string& word, const char* what) {
      const auto v = number(word);
      if (!v)
        throw fail(command + ": " + what + " " + parse::quoteValue(word) + " is not a number");
      if (!std::isfinite(*v))
        throw fail(command + ": " + what + " " + parse::quoteValue(word) + " is not finite");
      return *v;
    };
    auto vec3 = [&](const std::string& word, const char* what) {
      glm::dvec3 v(0.0);
      size_t from = 0;
      for (int i = 0; i < 3; ++i) {
        const size_t comma = word.find(',', from);
        if ((i == 2) != (comma == std::string::npos))
          throw fail(command + ": " + what + " expected x,y,z, got " + parse::quoteValue(word));
        v[i] = finite(word.substr(from, i == 2 ? std::string::npos : comma - from), what);
        from = comma + 1;
      }
      return v;
    };

    if (command == "frames") {
      wantArgs(1, "frames N");
      if (steps.empty()) throw fail("frames: no previous command to repeat");
      const auto n = number(words[1]);
      if (!n || !std::isfinite(*n) || *n != std::floor(*n))
        throw fail("frames: N '" + words[1] + "' is not a whole number");
      if (!(*n >= 1 && *n <= kMaxPathRepeat))
        throw fail("frames: N " + words[1] + " is out of range 1.." +
                   std::to_string(kMaxPathRepeat));
      PathStep repeat = steps.back();
      repeat.frames = uint32_t(*n);
      repeat.line = lineNo;
      steps.push_back(repeat);
      total += repeat.frames;
      if (total > kMaxPathFrames)
        throw fail("the path reaches " + std::to_string(total) +
                   " frames here; one run renders at "
                   "most " +
                   std::to_string(kMaxPathFrames) + " (split the path)");
      continue;
    }
    const std::optional<Move::Kind> kind = moveKindOf(command);
    if (command != "lookat" && !kind)
      throw fail("unknown command " + parse::quoteValue(command) +
                 " (expected lookat, yaw, pitch, roll, forward, strafe, rise or frames)");
    PathStep step;
    step.lookAt = !kind;
    step.line = lineNo;
    if (step.lookAt) {
      wantArgs(2, "lookat ex,ey,ez tx,ty,tz");
      step.eye = vec3(words[1], "eye");
      step.target = vec3(words[2], "target");
      if (step.eye == step.target) throw fail("lookat: eye equals target (no line of sight)");
    } else {
      const bool rotation = isRotation(*kind);
      wantArgs(1, rotation ? "D degrees" : "N units");
      step.move = moveFrom(*kind, finite(words[1], rotation ? "angle" : "distance"));
    }
    steps.push_back(step);
    if (++total > kMaxPathFrames)
      throw fail("the path reaches " + std::to_string(total) +
                 " frames here; one run renders at "
                 "most " +
                 std::to_string(kMaxPathFrames) + " (split the path)");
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
