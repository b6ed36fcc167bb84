// `lookout render`'s outputs beside the colour PNG: --depth-out (a 16-bit PNG of the distance
// along Out), --index-out (each pixel's point as its input index) and --shade edl (eye-dome
// lighting of the colour image), all from the camera's final depth (gpu/pixel_readback.h), for a
// single frame, every frame of a --path, or a streamed file (docs/conventions.md, "Depth and
// index images").
#pragma once

#include "app/render/render_frame.h"
#include "gpu/renderer.h"
#include "image/eye_dome.h"
#include "io/atomic_file.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lookout::app {

struct FrameOutputArgs {
  std::string depthOut, indexOut;
  std::string shade = "none";
};
void addFrameOutputOptions(CLI::App& cmd, FrameOutputArgs& args);

struct FrameOutputs {
  std::string depthOut, indexOut;  // "" for none
  std::optional<image::EdlParams> edl;
  gpu::ReadbackRequest request() const {
    return {!depthOut.empty() || edl.has_value(), !indexOut.empty()};
  }
};
// Throws UsageError naming --shade for a value that is not none, edl or edl:S[,R] (S > 0,
// R in 1..16).
FrameOutputs frameOutputs(const FrameOutputArgs& args);

// "d.png" -> "d_0001.png", "i.u32" -> "i_0001.u32", "i" -> "i_0001": the number before the
// extension, as --out's frames are numbered (digits as digitsFor gives).
std::string numberedName(const std::string& path, uint64_t number, int digits);
// Before any GPU work: each output (its first numbered name for a sequence) can be written, and
// the temp files of an earlier killed run of a single frame's outputs are removed.
void prepareOutputs(const FrameOutputs& outputs, bool numbered);

// An option's file: "--out" and its path.
struct NamedPath {
  std::string option, path;
};
// Before any work: throws UsageError when two outputs name one file (after following links and
// resolving "..": the second would replace the first), when an output is an input (it would be
// replaced before, or while, it is read), or when an output or input lies inside an output
// directory (--trace DIR is replaced as a whole). Empty paths are skipped.
void checkDistinctFiles(const std::vector<NamedPath>& outputs,
                        const std::vector<NamedPath>& inputs);

// What the outputs read of a drawn frame.
struct FrameData {
  std::vector<float> viewZ;           // per pixel, NaN where nothing was drawn; empty: not read
  std::span<const uint32_t> indices;  // per pixel; empty: not asked
  uint32_t width = 0, height = 0;
};
FrameData frameData(const FrameOutputs& outputs, const gpu::Renderer& renderer,
                    const gpu::ViewSettings& view);

// --shade on the camera's image: a copy shaded in `scratch` (the image itself without --shade).
OutImage shadeImage(const FrameOutputs& outputs, const FrameData& frame, OutImage image,
                    std::vector<uint8_t>& scratch);

// The depth and index files of one frame, written and closed; commit() renames them into place
// (with the colour PNG: all or none), and lines() says what each holds.
struct PendingOutputs {
  std::vector<std::unique_ptr<io::OutputFile>> files;
  std::vector<std::string> lines;
  void commit();
};
// `number` 0: the names as given; else numberedName(name, number, digits).
PendingOutputs writeOutputs(const FrameOutputs& outputs, const FrameData& frame, uint64_t number,
                            int digits);

// A streamed file's index image, chunk by chunk: each chunk's indices (the renderer's, local to
// the chunk) are offset by the chunk's first input index `base`, and a pixel takes them where the
// chunk's point is nearer than what the pixel had (of equal depths the earlier chunk's, the lower
// index, stays). Throws std::runtime_error for an index past 2^32 - 2.
struct StreamedIndices {
  std::vector<uint32_t> indices, depths;
  // `unorm24`: X8_D24 texels (compared in their low 24 bits), else D32_SFLOAT bits.
  void add(std::span<const uint32_t> chunkIndices, std::span<const uint32_t> depthTexels,
           bool unorm24, uint64_t base);
};

}  // namespace lookout::app
