// `lookout bench`'s mesh section: a generated model of about --mesh-triangles triangles (a
// rippled grid) written as OBJ and as binary PLY, each loaded as `render --scene FILE` loads it
// (Assimp, then the meshes placed into the library), against reading the file's bytes alone,
// interleaved rounds, medians.
#pragma once

#include "io/json_out.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::app {

struct MeshBenchRow {
  std::string format;  // "OBJ", "PLY binary"
  uint64_t triangles = 0, bytes = 0;
  double loadMs = 0, readMs = 0;  // medians: the whole load, the bytes read alone
};

std::vector<MeshBenchRow> benchMesh(uint64_t triangles, int rounds);
void printMeshBench(const std::vector<MeshBenchRow>& rows, int rounds);
io::Json meshBenchJson(const std::vector<MeshBenchRow>& rows);

}  // namespace lookout::app
