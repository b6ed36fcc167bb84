#include "app/bench/bench_record.h"

#include "app/bench/bench_util.h"
#include "app/cli/stopwatch.h"
#include "gpu/chunks.h"
#include "gpu/cull_pass.h"
#include "gpu/points.h"
#include "vk/resources.h"

#include <cstdio>
#include <vector>

namespace lookout::app {

namespace {

double usSince(Clock::time_point t) {
  return msSince(t) * 1000.0;
}

double recordUs(gpu::Submitter& submitter, gpu::CullPass& pass) {
  VkCommandBuffer cmd = submitter.begin();
  const auto t = Clock::now();
  pass.record(cmd);
  const double us = usSince(t);
  submitter.submitAndWait();  // a recording left unsubmitted, reset, upsets lavapipe 22.3
  return us;
}

}  // namespace

double RecordBench::cullPerChunkUs() const {
  return chunks > 1 ? (cullUs - cullOneUs) / double(chunks - 1) : 0;
}

RecordBench benchRecord(const gpu::Context& ctx, uint32_t chunks, int rounds) {
  const gpu::CullLimits device = gpu::cullLimitsOf(ctx);
  gpu::CullLimits small = device;
  const uint64_t quantum = gpu::chunkQuantum(device);
  small.maxBindingBytes = quantum * sizeof(glm::vec4);
  Pcg32 rng(7);
  std::vector<glm::vec4> points(quantum * chunks);
  for (glm::vec4& p : points)
    p = glm::vec4(rng.unitFloat() * 40 - 20, rng.unitFloat() * 40 - 20, rng.unitFloat() * 40 - 20,
                  1);
  gpu::Points uploaded(ctx);
  uploaded.set(points);
  const gpu::Buffer params(ctx, sizeof(gpu::CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                           gpu::MemoryUse::Upload);
  gpu::Submitter submitter(ctx);
  gpu::CullPass many(ctx), one(ctx);
  one.bind(uploaded.cullBindings(params), uploaded.chunks(), uploaded.maxGroups());

  std::vector<double> cull, cullOne, bind;
  std::fprintf(stderr, "bench: recording %u chunks...\n", chunks);
  for (int round = -1; round < rounds; ++round) {  // round -1 warms up (pipelines, memory)
    // Re-planning the chunks and binding the cull to them: what a frame after a change of the
    // points' chunks costs the host before it records.
    auto t = Clock::now();
    uploaded.setLimits(small);
    many.bind(uploaded.cullBindings(params), uploaded.chunks(), uploaded.maxGroups());
    const double b = usSince(t);
    const double c = recordUs(submitter, many);
    uploaded.setLimits(device);
    const double c1 = recordUs(submitter, one);
    if (round < 0) continue;
    bind.push_back(b);
    cull.push_back(c);
    cullOne.push_back(c1);
  }
  RecordBench r;
  r.chunks = chunks;
  r.rounds = rounds;
  r.cullUs = median(cull);
  r.cullOneUs = median(cullOne);
  r.bindUs = median(bind);
  return r;
}

void printRecordBench(const RecordBench& b) {
  std::printf(
      "\nrecord  %u chunks against 1, host time, median of %d interleaved rounds:\n"
      "        cull recorded: %.1f us against %.1f us, %.3f us a chunk (%.3f of the 1-chunk "
      "frame)\n"
      "        re-planning the chunks and binding the cull: %.1f us, %.3f us a chunk\n",
      b.chunks, b.rounds, b.cullUs, b.cullOneUs, b.cullPerChunkUs(),
      b.cullPerChunkUs() / b.cullOneUs, b.bindUs, b.bindUs / b.chunks);
}

void addRecordJson(io::Json& j, const RecordBench& b) {
  j["record_chunks"] = b.chunks;
  j["record_cull_us_per_chunk"] = b.cullPerChunkUs();
  j["record_cull_chunk_over_frame"] = b.cullPerChunkUs() / b.cullOneUs;
  j["record_bind_us_per_chunk"] = b.bindUs / b.chunks;
}

}  // namespace lookout::app
