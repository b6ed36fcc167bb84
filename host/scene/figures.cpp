#include "scene/figures.h"

#include "scene/figure_families.h"

#include <stdexcept>

namespace lookout::scene {

namespace {

struct Entry {
  const char* name;
  FigureScene (*make)(double aspect, const fig::Given& camera);
};

FigureScene buffersFigure(double aspect, const fig::Given& camera) {
  if (camera)
    throw std::invalid_argument(
        "buffers is a diagram of a frame, not geometry: it takes no camera option");
  return fig::buffers(aspect);
}

// In the article's order.
constexpr Entry kFigures[] = {
    {"axes", fig::axes},         {"look-up", fig::lookUp},   {"views", fig::views},
    {"new-axes", fig::newAxes},  {"up", fig::upVector},      {"rotations", fig::rotations},
    {"distance", fig::distance}, {"sphere", fig::sphere},    {"example", fig::example},
    {"verified", fig::verified}, {"buffers", buffersFigure},
};

}  // namespace

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Entry& e : kFigures) n.push_back(e.name);
    return n;
  }();
  return names;
}

FigureScene makeFigure(const std::string& name, double aspect,
                       const std::optional<Camera>& camera) {
  for (const Entry& e : kFigures)
    if (name == e.name) {
      FigureScene f = e.make(aspect, camera);
      f.name = name;
      return f;
    }
  std::string list;
  for (const std::string& n : figureNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("expected one of " + list + ", got '" + name + "'");
}

}  // namespace lookout::scene
