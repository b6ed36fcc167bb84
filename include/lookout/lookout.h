// lookout as a library: #include "lookout/lookout.h", link lookout::lookout
// (find_package(lookout CONFIG REQUIRED)). Everything throws lookout::Error (lookout/error.h).
#pragma once

#include "lookout/camera.h"
#include "lookout/cull.h"
#include "lookout/error.h"
#include "lookout/renderer.h"
#include "lookout/scene.h"
