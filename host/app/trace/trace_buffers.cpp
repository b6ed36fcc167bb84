// The trace's buffers as CSV: the input points, every segment's DrawCmd and SegmentStats, the
// survivors slot by slot with the holes, and the objects' stages.
#include "app/trace/trace.h"

#include "cpu/cull_objects.h"
#include "io/atomic_file.h"

#include <algorithm>
#include <cstdio>

namespace lookout::app {
namespace {

constexpr uint32_t kSegment = gpu::kPointsPerSegment;

void writePointRange(const std::string& path, std::span<const glm::vec4> points, size_t first,
                     size_t end) {
  io::writeAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "index,x,y,z\n");
    for (size_t i = first; i < end; ++i)
      std::fprintf(f, "%zu,%.9g,%.9g,%.9g\n", i, points[i].x, points[i].y, points[i].z);
  });
}

// The segments slot by slot: a survivor (its input index and view-space position) or a hole, a
// slot past the segment's vertexCount, which the draw does not read.
void writeSlots(const std::string& path, const gpu::CullOutput& out,
                const std::vector<size_t>& offset, size_t pointCount,
                const std::vector<size_t>& segments) {
  io::writeAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "segment,slot,kind,index,x,y,z\n");
    for (size_t s : segments) {
      const gpu::DrawCmd& c = out.drawCmds[s];
      const size_t slots = std::min<size_t>(kSegment, pointCount - s * kSegment);
      for (size_t k = 0; k < slots; ++k) {
        if (k >= c.vertexCount) {
          std::fprintf(f, "%zu,%zu,hole,,,,\n", s, c.firstVertex + k);
          continue;
        }
        const size_t i = offset[s] + k;
        const glm::vec4& v = out.survivors[i];
        std::fprintf(f, "%zu,%zu,survivor,%u,%.9g,%.9g,%.9g\n", s, c.firstVertex + k,
                     out.indices[i], v.x, v.y, v.z);
      }
    }
  });
}

}  // namespace

void writeTracePoints(const std::string& dir, std::span<const glm::vec4> points,
                      const gpu::CullOutput& out) {
  const size_t n = points.size();
  const size_t head = std::min<size_t>(n, kTracePoints);
  const size_t tail = n - std::min<size_t>(n, kTracePoints);
  writePointRange(dir + "/points_first.csv", points, 0, head);
  writePointRange(dir + "/points_last.csv", points, tail, n);

  const size_t segments = out.drawCmds.size();
  std::vector<size_t> offset(segments + 1, 0);  // where each segment's survivors start
  for (size_t s = 0; s < segments; ++s) offset[s + 1] = offset[s] + out.drawCmds[s].vertexCount;
  io::writeAtomically(dir + "/segments.csv", [&](std::FILE* f) {
    std::fprintf(f,
                 "segment,firstVertex,vertexCount,instanceCount,firstInstance,nonFinite,behind,"
                 "beyondFar,outsideSides,points,holes\n");
    for (size_t s = 0; s < segments; ++s) {
      const gpu::DrawCmd& c = out.drawCmds[s];
      const gpu::SegmentStats& w = out.segmentStats[s];
      const size_t slots = std::min<size_t>(kSegment, n - s * kSegment);
      std::fprintf(f, "%zu,%u,%u,%u,%u,%u,%u,%u,%u,%zu,%zu\n", s, c.firstVertex, c.vertexCount,
                   c.instanceCount, c.firstInstance, w.nonFinite, w.behind, w.beyondFar,
                   w.outsideSides, slots, slots - c.vertexCount);
    }
  });
  const auto range = [](size_t first, size_t end) {
    std::vector<size_t> r;
    for (size_t s = first; s < end; ++s) r.push_back(s);
    return r;
  };
  writeSlots(dir + "/survivors_first.csv", out, offset, n,
             range(0, (head + kSegment - 1) / kSegment));
  writeSlots(dir + "/survivors_last.csv", out, offset, n, range(tail / kSegment, segments));
  // And the first segments that are partly kept: survivors and holes in one segment.
  std::vector<size_t> mixed;
  for (size_t s = 0; s < segments && mixed.size() < kTracePoints / kSegment; ++s) {
    const size_t slots = std::min<size_t>(kSegment, n - s * kSegment);
    if (out.drawCmds[s].vertexCount > 0 && out.drawCmds[s].vertexCount < slots) mixed.push_back(s);
  }
  writeSlots(dir + "/survivors_mixed.csv", out, offset, n, mixed);
}

void writeTraceObjects(const std::string& dir, std::span<const glm::vec4> spheres,
                       std::span<const uint32_t> meshIds, const gpu::ObjectCameraParams& params,
                       gpu::DrawPath path, const std::vector<gpu::DrawIndexedCmd>& commands) {
  const gpu::ObjectCullParams p = gpu::objectCullParams(params);
  std::vector<cpu::Verdict> verdicts(spheres.size());
  for (size_t i = 0; i < spheres.size(); ++i) verdicts[i] = cpu::classifyObject(spheres[i], p);
  io::writeAtomically(dir + "/objects.csv", [&](std::FILE* f) {
    std::fprintf(f, "index,cx,cy,cz,r,mesh,d,t_minus_r,verdict\n");
    for (size_t i = 0; i < spheres.size(); ++i) {
      const glm::vec4& s = spheres[i];
      std::fprintf(f, "%zu,%.9g,%.9g,%.9g,%.9g,%u,%.9g,%.9g,%s\n", i, s.x, s.y, s.z, s.w,
                   meshIds[i], cpu::objectDistance(s, params.eye, params.Out), params.Out.w - s.w,
                   cpu::verdictName(verdicts[i]));
    }
  });
  // Count: the kept objects of each tile; scan: where each tile's first command goes (the
  // exclusive prefix sum); write puts each kept object's command at its tile's slot plus its
  // rank in the tile.
  io::writeAtomically(dir + "/object_tiles.csv", [&](std::FILE* f) {
    std::fprintf(f, "tile,first_object,objects,kept,first_slot\n");
    uint32_t slot = 0;
    for (size_t first = 0; first < spheres.size(); first += gpu::kObjectTileSize) {
      const size_t end = std::min<size_t>(spheres.size(), first + gpu::kObjectTileSize);
      const auto kept =
          uint32_t(std::count(verdicts.begin() + std::ptrdiff_t(first),
                              verdicts.begin() + std::ptrdiff_t(end), cpu::Verdict::Kept));
      std::fprintf(f, "%zu,%zu,%zu,%u,%u\n", first / gpu::kObjectTileSize, first, end - first, kept,
                   slot);
      slot += kept;
    }
  });
  io::writeAtomically(dir + "/object_commands.csv", [&](std::FILE* f) {
    std::fprintf(f,
                 "draw_path,slot,indexCount,instanceCount,firstIndex,vertexOffset,"
                 "firstInstance\n");
    for (size_t i = 0; i < commands.size(); ++i) {
      const gpu::DrawIndexedCmd& c = commands[i];
      std::fprintf(f, "%s,%zu,%u,%u,%u,%d,%u\n", gpu::drawPathName(path), i, c.indexCount,
                   c.instanceCount, c.firstIndex, c.vertexOffset, c.firstInstance);
    }
  });
}

}  // namespace lookout::app
