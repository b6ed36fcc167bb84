#include "app/render/render_options.h"

#include <map>

namespace lookout::app {

namespace {

const char* const kPathFooter =
    "Path (--path FILE): one command per line, '#' starts a comment:\n"
    "  lookat ex,ey,ez tx,ty,tz       a new camera at e looking at t (World Up as given)\n"
    "  yaw D | pitch D | roll D       rotate by D degrees, as --yaw/--pitch/--roll\n"
    "  forward N | strafe N | rise N  move by N units, as --forward/--strafe/--rise\n"
    "  frames N                       the previous command N more times (1..100000;\n"
    "                                 at most 1000000 frames in all)\n"
    "The camera starts as the camera options above make it (with none: the article's\n"
    "camera, pitched 45). Every command except frames applies once and renders one frame;\n"
    "frames N renders N more (after a lookat: the same view held). The starting camera\n"
    "itself is not rendered: begin with 'forward 0' to include it. Frames go to --out with\n"
    "a number: --out walk.png writes walk_0001.png, walk_0002.png, ... (each atomically;\n"
    "existing files are replaced). --stats then holds one entry per frame.";

// --lod, --lod-pixels, --point-budget, --cache-mb: how an index is drawn.
void addIndexOptions(CLI::App* cmd, IndexRenderArgs& args) {
  cmd->add_option("--lod", args.lod,
                  "With an index: on (the nodes the camera sees, coarser where they are far) or "
                  "off (every node, every point: the image of the flat file)")
      ->transform(CLI::Validator(
          [](std::string& text) -> std::string {
            if (text != "on" && text != "off") return "expected on or off, got '" + text + "'";
            text = text == "on" ? "1" : "0";
            return "";
          },
          "", ""))
      ->type_name("on|off")
      ->default_str("on");
  cmd->add_option("--lod-pixels", args.lodPixels,
                  "With an index: refine a node while its points are more than P pixels apart "
                  "on screen; points are then drawn max(P, --point-size) wide")
      ->type_name("P")
      ->capture_default_str();
  cmd->add_option("--point-budget", args.pointBudget,
                  "With an index: draw at most N points a frame, the nodes largest on screen "
                  "first (0: no budget)")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--cache-mb", args.cacheMiB,
                  "With an index: the nodes' points kept in memory between frames, MiB (least "
                  "recently used dropped first)")
      ->type_name("M")
      ->capture_default_str();
}

void addSceneOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--scene", a.scene,
                  "Scene to draw: default (a lattice of point spheres around the article's "
                  "camera with meshes at its empty corners), lattice (its points alone), grid (a "
                  "ground grid; try --pitch -20), cloud or cloud:N (N points in a "
                  "ball, 1M by default), objects or objects:N (an object field of instanced "
                  "meshes culled by their bounding spheres, 10000 by default), mix (the grid, a "
                  "point cloud and 1500 objects in one image and one depth buffer; try --pitch "
                  "-10), a point file read as `lookout cull --points` reads it (.ply .las .xyz "
                  ".csv .txt .f32), or a mesh file (.obj .ply with faces .stl .gltf .glb .off .dae "
                  ".fbx .3ds .3mf) drawn once where the file puts it, in its own colours, or a "
                  "Potree 2.0 index (a directory, or its metadata.json: `lookout index`) drawn "
                  "at a level of detail. A "
                  "file given no camera option is framed as --fit frames it")
      ->type_name("NAME|FILE|DIR")
      ->capture_default_str();
  addIndexOptions(cmd, a.index);
  cmd->add_option("--mesh", a.mesh,
                  "With --scene objects, objects:N or mix: draw every object as this mesh file "
                  "(as --scene reads one, all its meshes as one), scaled so its bounding sphere "
                  "is the object's")
      ->type_name("FILE");
  cmd->add_option("--draw-path", a.drawPath,
                  "How objects are drawn: count (vkCmdDrawIndexedIndirectCount with a GPU-written "
                  "draw count; needs drawIndirectCount), per-object (one command per object, "
                  "instanceCount 0 or 1; every device), or auto (count when the device has it)")
      ->type_name("auto|count|per-object")
      ->capture_default_str();
  const std::map<std::string, gpu::RasterKind> rasters = {
      {"auto", gpu::RasterKind::Auto},
      {"pipeline", gpu::RasterKind::Pipeline},
      {"compute", gpu::RasterKind::Compute},
      {"compute32", gpu::RasterKind::Compute32}};
  addStreamOption(*cmd, a.stream,
                  "How a point file is read: auto (streamed in chunks of 4M points, in memory "
                  "bounded by a few chunks, when its header gives more than 8M points and one "
                  "frame is drawn), always, or never (loaded whole)");
  cmd->add_option("--raster", a.raster,
                  "How points are drawn: compute (a compute pass keeps the nearest point of each "
                  "pixel with one 64-bit atomicMin, then one draw resolves it; faster on a CPU "
                  "device), compute32 (its two-pass 32-bit fallback, for devices without 64-bit "
                  "atomics), pipeline (fixed-function points from vkCmdDrawIndirect), or auto "
                  "(compute when the device and the image allow it). The same pixels lit, at the "
                  "same depths; a tie of depths may show another point")
      ->transform(CLI::Validator(
          [rasters](std::string& text) -> std::string {
            const auto it = rasters.find(text);
            if (it == rasters.end())
              return "expected auto, compute, compute32 or pipeline, got '" + text + "'";
            text = std::to_string(int(it->second));
            return "";
          },
          "", ""))
      ->type_name("auto|compute|compute32|pipeline")
      ->default_str("auto");
}

void addImageAndCullOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--size", a.view.size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--fov", a.view.fovDegrees, "Vertical field of view, degrees")
      ->capture_default_str();
  cmd->add_option("--near", a.view.nearPlane, "Near clip distance for drawing")
      ->capture_default_str();
  cmd->add_option("--far", a.view.farPlane, "Far clip distance for drawing")->capture_default_str();
  cmd->add_option("--tolerance", a.tolerance,
                  "Cull tolerance t: keep a point iff (p - eye).Out > t (the article's 0 = behind "
                  "the camera)")
      ->capture_default_str();
  addCullModeOption(*cmd, a.mode,
                    "Cull mode: behind (the article's test) or frustum (also the far plane and "
                    "the four sides of the view; t is at least --near)");
  cmd->add_option("--point-size", a.view.pointSize,
                  "Point size in pixels (clamped to the device's range)")
      ->capture_default_str();
  cmd->add_option("--background", a.view.background,
                  "Background colour r,g,b, each 0..1 as it appears in the PNG (sRGB): 1,1,1 is "
                  "white, 0.5,0.5,0.5 mid grey (default: near-black, 0.05,0.05,0.11); transparent: "
                  "the default colour with alpha 0 wherever no point or mesh was drawn")
      ->type_name("r,g,b|transparent")
      ->check(backgroundCheck());
}

void addOutputOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--out", a.out,
                  "Output PNG (written atomically); with --path the frames' names: NAME_0001.png")
      ->capture_default_str();
  cmd->add_option("--path", a.path, "Render a numbered sequence along a camera path (see below)")
      ->type_name("FILE");
  cmd->add_option("--observer", a.observer,
                  "Write what a second camera, behind, above and beside this one, sees: every "
                  "point coloured by this camera's cull (kept orange, behind blue, other reasons "
                  "purple), every object's mesh likewise (kept orange, culled blue), and this "
                  "camera's Out vector (green), Right/Up axes, cull plane (blue) "
                  "and frustum (white) as lines: the article's Figures 8 and 9. Alone: the "
                  "observer's view only; side-by-side: the camera's view left and the observer's "
                  "right, in one image twice as wide")
      ->expected(0, 1)
      ->default_str("only")
      ->check(CLI::IsMember({"only", "side-by-side"}).description(""))
      ->type_name("[only|side-by-side]");
  cmd->add_option("--stats", a.stats,
                  "Also write counts and per-stage times as JSON (with --path: per frame)")
      ->type_name("F.json");
  cmd->add_option("--trace", a.trace,
                  "Also write every stage of the frame into DIR: camera.json, the input points, "
                  "every segment's DrawCmd and SegmentStats, the survivors with their holes, the "
                  "objects' stages, the image after each pass (docs/trace.md)")
      ->type_name("DIR")
      ->excludes("--path");
  addFrameOutputOptions(*cmd, a.outputs);
}

}  // namespace

void addRenderOptions(CLI::App* cmd, RenderArgs& a) {
  addSceneOptions(cmd, a);
  addImageAndCullOptions(cmd, a);
  addSceneViewOptions(*cmd, a.sceneView);
  addOutputOptions(cmd, a);
  addDeviceOptions(*cmd, a.device);
  addCameraOptions(*cmd, a.camera);
  addCameraFileOptions(*cmd, a.cameraFile, a.view, a.axes);
  addViewOption(*cmd, a.camera);
  addAxesOptions(*cmd, a.axes);
  cmd->footer(cmd->get_footer() + "\n\n" + kPathFooter);
}

}  // namespace lookout::app
