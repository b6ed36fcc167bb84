#include "app/bench/bench_mesh.h"

#include "app/bench/bench_util.h"
#include "app/cli/stopwatch.h"
#include "scene/mesh_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace lookout::app {

namespace {

// An n x n grid of vertices, two triangles a cell, rippled so it is not flat.
struct Grid {
  uint32_t n;
  float x(uint32_t i) const { return float(i) / float(n - 1); }
  float y(uint32_t i, uint32_t j) const {
    return 0.1f * std::sin(10.0f * x(i)) * std::cos(10.0f * x(j));
  }
};

void writeObj(const std::string& path, const Grid& g) {
  std::ofstream out(path, std::ios::binary);
  char line[96];
  for (uint32_t i = 0; i < g.n; ++i)
    for (uint32_t j = 0; j < g.n; ++j) {
      const int len = std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", double(g.x(i)),
                                    double(g.y(i, j)), double(g.x(j)));
      out.write(line, len);
    }
  for (uint32_t i = 0; i + 1 < g.n; ++i)
    for (uint32_t j = 0; j + 1 < g.n; ++j) {
      const uint32_t a = i * g.n + j + 1, b = a + g.n;
      const int len = std::snprintf(line, sizeof line, "f %u %u %u\nf %u %u %u\n", a, b, a + 1,
                                    a + 1, b, b + 1);
      out.write(line, len);
    }
  if (!out) throw std::runtime_error("bench: cannot write " + path);
}

void writePly(const std::string& path, const Grid& g) {
  std::ofstream out(path, std::ios::binary);
  const uint64_t faces = 2ull * (g.n - 1) * (g.n - 1);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << uint64_t(g.n) * g.n
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << faces
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (uint32_t i = 0; i < g.n; ++i)
    for (uint32_t j = 0; j < g.n; ++j) {
      const float v[3] = {g.x(i), g.y(i, j), g.x(j)};
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  for (uint32_t i = 0; i + 1 < g.n; ++i)
    for (uint32_t j = 0; j + 1 < g.n; ++j) {
      const int32_t a = int32_t(i * g.n + j), b = a + int32_t(g.n);
      const int32_t t[2][3] = {{a, b, a + 1}, {a + 1, b, b + 1}};
      for (const auto& f : t) {
        out.put(3);
        out.write(reinterpret_cast<const char*>(f), sizeof f);
      }
    }
  if (!out) throw std::runtime_error("bench: cannot write " + path);
}

double readMs(const std::string& path) {
  const Clock::time_point t = Clock::now();
  std::ifstream in(path, std::ios::binary);
  std::vector<char> buf(size_t(1) << 20);
  while (in.read(buf.data(), std::streamsize(buf.size())) || in.gcount() > 0) {
  }
  return msSince(t);
}

double loadMs(const std::string& path, uint64_t& triangles) {
  const Clock::time_point t = Clock::now();
  const scene::MeshFileData data = scene::readMeshFile(path);
  scene::MeshLibrary library;
  scene::addMeshParts(library, data, path, false);
  triangles = data.triangles();
  return msSince(t);
}

}  // namespace

std::vector<MeshBenchRow> benchMesh(uint64_t triangles, int rounds) {
  const Grid g{uint32_t(std::max(2.0, std::round(std::sqrt(double(triangles) / 2.0)) + 1))};
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("lookout_bench_mesh_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::vector<MeshBenchRow> rows = {{"OBJ"}, {"PLY binary"}};
  const std::string paths[2] = {(dir / "grid.obj").string(), (dir / "grid.ply").string()};
  try {
    writeObj(paths[0], g);
    writePly(paths[1], g);
    std::vector<double> load[2], read[2];
    for (int r = 0; r < rounds; ++r)
      for (int k = 0; k < 2; ++k) {  // interleaved
        read[k].push_back(readMs(paths[k]));
        load[k].push_back(loadMs(paths[k], rows[k].triangles));
      }
    for (int k = 0; k < 2; ++k) {
      rows[k].bytes = std::filesystem::file_size(paths[k]);
      rows[k].loadMs = median(load[k]);
      rows[k].readMs = median(read[k]);
    }
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
  std::filesystem::remove_all(dir);
  return rows;
}

void printMeshBench(const std::vector<MeshBenchRow>& rows, int rounds) {
  std::printf(
      "\nmesh    a generated grid model loaded as `render --scene FILE` loads it (Assimp, "
      "then placed), median of %d interleaved rounds, against reading its bytes:\n",
      rounds);
  for (const MeshBenchRow& r : rows)
    std::printf("  %-10s %9llu triangles %6.1f MB  load %8.1f ms  read %7.1f ms  load/read %.1fx\n",
                r.format.c_str(), static_cast<unsigned long long>(r.triangles),
                double(r.bytes) / 1e6, r.loadMs, r.readMs,
                r.readMs > 0 ? r.loadMs / r.readMs : 0.0);
}

io::Json meshBenchJson(const std::vector<MeshBenchRow>& rows) {
  io::Json j = io::Json::array();
  for (const MeshBenchRow& r : rows)
    j.push_back({{"format", r.format},
                 {"triangles", r.triangles},
                 {"bytes", r.bytes},
                 {"load_ms", r.loadMs},
                 {"read_ms", r.readMs}});
  return j;
}

}  // namespace lookout::app
