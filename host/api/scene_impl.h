// What a lookout::Scene holds: the scene as the command line loads it (scene/scene_source.h),
// its colours applied, immutable once made.
#pragma once

#include "api/internal.h"
#include "lookout/scene.h"

#include <string>

namespace lookout::v1 {

struct Scene::Impl {
  scene::SceneSource source;
  std::string format;
};

}  // namespace lookout::v1
