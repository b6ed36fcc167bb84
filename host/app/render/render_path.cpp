#include "app/render/render_path.h"

#include "app/cli/axes_options.h"

#include "app/cli/gpu_session.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "app/render/index_scene.h"
#include "io/atomic_file.h"
#include "io/png_queue.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <optional>
#include <stdexcept>

namespace lookout::app {

std::string frameName(const std::string& out, uint64_t number, int digits) {
  std::string stem = out;
  if (stem.size() >= 4) {
    std::string ext = stem.substr(stem.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](char c) { return char(std::tolower(c)); });
    if (ext == ".png") stem.resize(stem.size() - 4);
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%0*llu.png", digits, (unsigned long long)number);
  return stem + buf;
}

int digitsFor(uint64_t frames) {
  int d = 1;
  for (uint64_t n = frames; n >= 10; n /= 10) ++d;
  return std::max(d, 4);
}

void checkPath(const std::string& file, const std::vector<scene::PathStep>& steps, Camera c) {
  for (const scene::PathStep& step : steps) {
    for (uint32_t i = 0; i < step.frames; ++i) {
      try {
        scene::applyStep(c, step);
      } catch (const MathError& e) {
        throw scene::CameraPathError(file + ":" + std::to_string(step.line) + ": " + e.what());
      }
      const glm::dvec4 t = transformOf(c) * glm::dvec4(0, 0, 0, 1);
      if (!(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z)))
        throw scene::CameraPathError(file + ":" + std::to_string(step.line) +
                                     ": the eye goes too far out: Tr overflows");
    }
  }
}

namespace {

struct FrameRecord {
  std::string file;
  size_t line = 0;
  Camera camera;
  gpu::FrameResult result;
  double renderMs = 0;   // host wall time of Renderer::run (cull, draw, readback)
  double pngWaitMs = 0;  // blocked on the writer queue (the writer was behind)
};

// What the summary needs of the frames: their number, the sums, the last one; and every frame
// only for --stats (a long path would otherwise hold them all).
struct Frames {
  uint64_t done = 0;
  double renderSum = 0, waitSum = 0;
  FrameRecord last;
  std::vector<FrameRecord> kept;
};

// "f_0001.png  5 kept, 3 objects kept  1.2 ms": the plain progress line after the count.
std::string progressLine(const FrameRecord& f) {
  char buf[96];
  std::string line = f.file;
  std::snprintf(buf, sizeof buf, "  %llu kept", (unsigned long long)f.result.stats.kept);
  line += buf;
  if (f.result.objects) {
    std::snprintf(buf, sizeof buf, ", %u objects kept", f.result.objects->stats.kept);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, "  %.1f ms", f.renderMs + f.pngWaitMs);
  return line + buf;
}

// The camera of the frame after frame i of steps[k] (`camera` that frame's); none after the last.
std::optional<Camera> nextCamera(const std::vector<scene::PathStep>& steps, size_t k, uint32_t i,
                                 Camera camera) {
  if (i + 1 < steps[k].frames) {
    scene::applyStep(camera, steps[k]);
    return camera;
  }
  for (size_t j = k + 1; j < steps.size(); ++j) {
    if (steps[j].frames == 0) continue;
    scene::applyStep(camera, steps[j]);
    return camera;
  }
  return std::nullopt;
}

// Every frame of the path in order, each pushed to the writer, into `frames`; stops early if
// the writer failed (writer.finish() then throws its error) or a stop signal came.
void drawFrames(const PathRun& run, const std::vector<scene::PathStep>& steps, Camera camera,
                const gpu::ViewSettings& view, const scene::SceneSource& source, const Gpu& g,
                io::PngQueue& writer, Clock::time_point loopStart, Frames& frames) {
  const uint64_t total = scene::frameCount(steps);
  const int digits = digitsFor(total);
  if (!run.stats.empty()) {
    try {
      frames.kept.reserve(size_t(total));
    } catch (const std::bad_alloc&) {
      throw std::runtime_error("--stats: cannot hold the stats of " + std::to_string(total) +
                               " frames in memory (" + std::to_string(total * sizeof(FrameRecord)) +
                               " bytes); render the path in parts");
    }
  }
  Progress progress(total);
  bool stop = false;
  std::vector<uint8_t> scratch;  // --observer side-by-side: the composed frame
  std::vector<uint8_t> shaded;   // --shade
  for (size_t k = 0; k < steps.size(); ++k) {
    const scene::PathStep& step = steps[k];
    for (uint32_t i = 0; i < step.frames && !stop; ++i) {
      scene::applyStep(camera, step);  // checked by checkPath: cannot throw here
      FrameRecord f;
      f.file = frameName(run.out, frames.done + 1, digits);
      f.line = step.line;
      f.camera = camera;
      const FrameInputs in = frameInputs(camera, run.cull, view, run.observer, source);
      // An index loads the next frame's nodes while this one draws: the cameras are known.
      std::optional<FrameInputs> next;
      if (g.index)
        if (const std::optional<Camera> c = nextCamera(steps, k, i, camera))
          next = frameInputs(*c, run.cull, view, run.observer, source);
      const auto t = Clock::now();
      f.result = renderFrame(g, in, next ? &*next : nullptr);
      f.renderMs = msSince(t);
      // pixels() is overwritten by the next render: the queue takes a copy.
      const FrameData data = frameData(run.outputs, g.renderer, in.view);
      const OutImage image = shadeImage(
          run.outputs, data, outImage(run.observer, g.renderer, in.view, scratch), shaded);
      stop = !writer.push(f.file, image.pixels, image.width, image.height, &f.pngWaitMs);
      if (stop) break;
      writeOutputs(run.outputs, data, frames.done + 1, digits).commit();
      ++frames.done;
      frames.renderSum += f.renderMs;
      frames.waitSum += f.pngWaitMs;
      progress.item(frames.done, progressLine(f), msSince(loopStart) / double(frames.done));
      if (!run.stats.empty()) frames.kept.push_back(f);
      frames.last = std::move(f);
      stop = StopOnSignal::received() != 0;  // the frame in flight is queued: it is finished
    }
    if (stop) break;
  }
  progress.end();
}

// "wrote 29 frames, walk_0001.png .. walk_0029.png" or "wrote no frame".
std::string writtenFrames(const std::string& out, size_t written, int digits) {
  if (written == 0) return "wrote no frame";
  return "wrote " + std::to_string(written) + (written == 1 ? " frame, " : " frames, ") +
         frameName(out, 1, digits) +
         (written == 1 ? std::string() : " .. " + frameName(out, written, digits));
}

// The frames of a path are each a whole file; a run that stops early keeps them, and says which.
std::string stoppedLine(const std::string& why, size_t frame, uint64_t total, const PathRun& run,
                        size_t written, int digits) {
  return why + " (at frame " + std::to_string(frame) + " of " + std::to_string(total) + "); " +
         writtenFrames(run.out, written, digits);
}

// Temp files of an earlier lookout killed while writing this path's frames: "<stem>_<digits>.png"
// followed by ".tmp.<pid>" of a process that is gone.
void removeStaleFrameTemps(const std::string& out) {
  const std::filesystem::path first(frameName(out, 1, 4));
  const std::string stem =
      first.filename().string().substr(0, first.filename().string().size() - 9);
  io::removeStaleTemps(first.parent_path().string(), [&](std::string_view name) {
    if (!name.starts_with(stem + "_") || !name.ends_with(".png")) return false;
    const std::string_view number = name.substr(stem.size() + 1, name.size() - stem.size() - 5);
    return !number.empty() && number.find_first_not_of("0123456789") == std::string_view::npos;
  });
}

io::Json pathStatsJson(const PathRun& run, const Frames& frames, const std::vector<double>& pngMs,
                       const Stages& stages, const scene::FileAxes& axes) {
  io::Json j = {{"path", run.pathFile},
                {"frame_count", frames.kept.size()},
                {"stages_ms", stagesJson(stages)},
                {"frames", io::Json::array()}};
  for (size_t i = 0; i < frames.kept.size(); ++i) {
    const FrameRecord& f = frames.kept[i];
    io::Json entry = {{"frame", i + 1}, {"file", f.file}, {"line", f.line}};
    addFrameJson(entry, fileCamera(f.camera, axes), f.result);
    entry["stages_ms"] = {{"gpu_frame", f.renderMs},
                          {"png_wait", f.pngWaitMs},
                          {"png", i < pngMs.size() ? pngMs[i] : 0.0}};
    j["frames"].push_back(entry);
  }
  return j;
}

}  // namespace

int renderPath(const PathRun& run, const std::vector<scene::PathStep>& steps, const Camera& start,
               const gpu::ViewSettings& view, const scene::SceneSource& source, const Gpu& g,
               Stages& stages, Clock::time_point begin) {
  const uint64_t total = scene::frameCount(steps);
  const int digits = digitsFor(total);
  printCamera("start ", start, source.axes);
  printDevice(g.ctx);
  std::printf("path    %s: %zu commands, %llu frames -> %s .. %s\n", run.pathFile.c_str(),
              steps.size(), (unsigned long long)total, frameName(run.out, 1, digits).c_str(),
              frameName(run.out, total, digits).c_str());

  removeStaleFrameTemps(run.out);
  const StopOnSignal stopOnSignal;
  io::PngQueue writer(2);  // two frames in flight: one being encoded, one waiting
  const auto loopStart = Clock::now();
  Frames frames;
  try {
    drawFrames(run, steps, start, view, source, g, writer, loopStart, frames);
  } catch (const std::exception& e) {
    try {
      writer.finish();  // the frames already queued are whole: keep them
    } catch (const std::exception&) {
    }
    throw std::runtime_error(
        stoppedLine(e.what(), frames.done + 1, total, run, writer.written(), digits));
  }
  const double loopMs = msSince(loopStart);
  auto t = Clock::now();
  try {
    writer.finish();
  } catch (const std::exception& e) {
    throw std::runtime_error(
        stoppedLine(e.what(), writer.written() + 1, total, run, writer.written(), digits));
  }
  const double drainMs = msSince(t);
  if (const int signal = StopOnSignal::received()) {
    std::fprintf(stderr, "lookout: stopped by %s after frame %llu of %llu; %s\n",
                 signalName(signal), (unsigned long long)frames.done, (unsigned long long)total,
                 writtenFrames(run.out, writer.written(), digits).c_str());
    return 128 + signal;
  }
  stages.emplace_back("frames", loopMs);
  stages.emplace_back("png_drain", drainMs);
  stages.emplace_back("total", msSince(begin));

  double pngSum = 0;
  const std::vector<double> pngMs = writer.writeMs();
  for (const double ms : pngMs) pngSum += ms;
  const double n = double(std::max<uint64_t>(frames.done, 1));
  printCamera("end   ", frames.last.camera, source.axes);
  printSceneNote(source);
  printFrameStats(source, frames.last.result);  // the last frame
  if (g.index) g.index->printLine();
  printStages(stages);
  std::printf(
      "frame   %.1f ms each: gpu frame %.1f ms + waiting for the PNG writer %.1f ms; PNG encode "
      "%.1f ms on the writer thread, overlapped\n",
      loopMs / n, frames.renderSum / n, frames.waitSum / n, pngSum / n);
  if (!run.stats.empty()) {
    io::Json j = pathStatsJson(run, frames, pngMs, stages, source.axes);
    if (g.index) j["index"] = g.index->statsJson();  // the last frame's selection
    io::writeJsonFile(run.stats, j);
  }
  std::printf("wrote   %llu frames %s .. %s (%ux%u) in %.0f ms\n", (unsigned long long)frames.done,
              frameName(run.out, 1, digits).c_str(), frames.last.file.c_str(),
              run.observer == ObserverMode::SideBySide ? 2 * view.width : view.width, view.height,
              msSince(begin));
  return validationExitCode(g.ctx, 0);
}

}  // namespace lookout::app
