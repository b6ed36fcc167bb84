// consumer FILE OUT.png: FILE drawn from the article's camera into a 320x180 PNG, through the
// installed library alone (README, "From your own program", quotes this).
#include <lookout/lookout.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) return 64;
  try {
    lookout::Renderer renderer({.width = 320, .height = 180});
    const lookout::Scene scene = lookout::Scene::read(argv[1]);
    const lookout::Image image = renderer.render(scene, lookout::Camera::article());
    lookout::writePng(argv[2], image);
  } catch (const lookout::Error& e) {
    std::fprintf(stderr, "lookout: %s\n", e.what());
    return e.exitCode();
  }
}
