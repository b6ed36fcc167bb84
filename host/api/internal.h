// lookout's internal types under names of their own, for the API layer: the public headers
// (include/lookout/, inline namespace v1) reuse the names Camera, CullStats, CullMode and cpu, so
// once they are included `lookout::Camera` is ambiguous in any internal header included after
// them. So this is the one place the API layer includes internal headers, and every file of the
// layer includes it (directly or through convert.h) before any public header. The layer's files
// then reopen the public namespace as `lookout::v1` (inline from its first definition, so no
// `inline` again): clang-format 14 cannot agree with a `lookout::inline v1` closing comment.
#pragma once

#include "cpu/cull.h"
#include "cull/cull_settings.h"
#include "cull/cull_stats.h"
#include "gpu/cull_params.h"
#include "gpu/renderer.h"
#include "image/depth_image.h"
#include "io/camera_json.h"
#include "io/png_write.h"
#include "math/camera.h"
#include "math/move.h"
#include "math/view_matrix.h"
#include "scene/color_mode.h"
#include "scene/file_axes.h"
#include "scene/mesh_color.h"
#include "scene/scene_source.h"
#include "vk/context.h"

namespace lookout::api {

using InCamera = ::lookout::Camera;
using InCullStats = ::lookout::CullStats;
using InCullMode = ::lookout::CullMode;
using InCullSettings = ::lookout::CullSettings;
namespace incpu = ::lookout::cpu;

}  // namespace lookout::api
