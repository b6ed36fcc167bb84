#include "app/render_path.h"

#include "app/gpu_session.h"
#include "app/progress.h"
#include "io/png_queue.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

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
  Frame result;
  double renderMs = 0;   // host wall time of PointRenderer::render (cull, draw, readback)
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
  std::snprintf(buf, sizeof buf, "  %llu kept", (unsigned long long)f.result.points.stats.kept);
  line += buf;
  if (f.result.objects) {
    std::snprintf(buf, sizeof buf, ", %u objects kept", f.result.objects->stats.kept);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, "  %.1f ms", f.renderMs + f.pngWaitMs);
  return line + buf;
}

// Every frame of the path in order, each pushed to the writer; stops early if the writer failed
// (writer.finish() then throws its error).
Frames drawFrames(const PathRun& run, const std::vector<scene::PathStep>& steps, Camera camera,
                  const gpu::ViewSettings& view, const scene::SceneSource& source, const Gpu& g,
                  io::PngQueue& writer, Clock::time_point loopStart) {
  const uint64_t total = scene::frameCount(steps);
  const int digits = digitsFor(total);
  Frames frames;
  if (!run.stats.empty()) frames.kept.reserve(size_t(total));
  Progress progress(total);
  bool writerFailed = false;
  std::vector<uint8_t> scratch;  // --observer side-by-side: the composed frame
  for (const scene::PathStep& step : steps) {
    for (uint32_t i = 0; i < step.frames && !writerFailed; ++i) {
      scene::applyStep(camera, step);  // checked by checkPath: cannot throw here
      FrameRecord f;
      f.file = frameName(run.out, ++frames.done, digits);
      f.line = step.line;
      f.camera = camera;
      const FrameInputs in = frameInputs(camera, run.cull, view, run.observer, source);
      const auto t = Clock::now();
      f.result = renderFrame(g, in);
      f.renderMs = msSince(t);
      // pixels() is overwritten by the next render: the queue takes a copy.
      const OutImage image = outImage(run.observer, g.renderer, in.view, scratch);
      writerFailed = !writer.push(f.file, image.pixels, image.width, image.height, &f.pngWaitMs);
      frames.renderSum += f.renderMs;
      frames.waitSum += f.pngWaitMs;
      progress.item(frames.done, progressLine(f), msSince(loopStart) / double(frames.done));
      if (!run.stats.empty()) frames.kept.push_back(f);
      frames.last = std::move(f);
    }
  }
  progress.end();
  return frames;
}

io::Json pathStatsJson(const PathRun& run, const Frames& frames, const std::vector<double>& pngMs,
                       const Stages& stages) {
  io::Json j = {{"path", run.pathFile},
                {"frame_count", frames.kept.size()},
                {"stages_ms", stagesJson(stages)},
                {"frames", io::Json::array()}};
  for (size_t i = 0; i < frames.kept.size(); ++i) {
    const FrameRecord& f = frames.kept[i];
    io::Json entry = {{"frame", i + 1}, {"file", f.file}, {"line", f.line}};
    addFrameJson(entry, f.camera, f.result);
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
  printCamera("start ", start);
  printDevice(g.ctx);
  std::printf("path    %s: %zu commands, %llu frames -> %s .. %s\n", run.pathFile.c_str(),
              steps.size(), (unsigned long long)total, frameName(run.out, 1, digits).c_str(),
              frameName(run.out, total, digits).c_str());

  io::PngQueue writer(2);  // two frames in flight: one being encoded, one waiting
  const auto loopStart = Clock::now();
  const Frames frames = drawFrames(run, steps, start, view, source, g, writer, loopStart);
  const double loopMs = msSince(loopStart);
  auto t = Clock::now();
  writer.finish();  // throws the writer's first error: one line, exit 2 (main)
  const double drainMs = msSince(t);
  stages.emplace_back("frames", loopMs);
  stages.emplace_back("png_drain", drainMs);
  stages.emplace_back("total", msSince(begin));

  double pngSum = 0;
  const std::vector<double> pngMs = writer.writeMs();
  for (const double ms : pngMs) pngSum += ms;
  const double n = double(std::max<uint64_t>(frames.done, 1));
  printCamera("end   ", frames.last.camera);
  printSceneNote(source);
  printFrameStats(source, frames.last.result);  // the last frame
  printStages(stages);
  std::printf(
      "frame   %.1f ms each: gpu frame %.1f ms + waiting for the PNG writer %.1f ms; PNG encode "
      "%.1f ms on the writer thread, overlapped\n",
      loopMs / n, frames.renderSum / n, frames.waitSum / n, pngSum / n);
  if (!run.stats.empty()) io::writeJsonFile(run.stats, pathStatsJson(run, frames, pngMs, stages));
  std::printf("wrote   %llu frames %s .. %s (%ux%u) in %.0f ms\n", (unsigned long long)frames.done,
              frameName(run.out, 1, digits).c_str(), frames.last.file.c_str(),
              run.observer == ObserverMode::SideBySide ? 2 * view.width : view.width, view.height,
              msSince(begin));
  return validationExitCode(g.ctx, 0);
}

}  // namespace lookout::app
