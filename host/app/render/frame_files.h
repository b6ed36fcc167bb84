// The files of one drawn frame of `lookout render`, all or none: the PNG (--out), --depth-out and
// --index-out, --stats and --camera-out are each written to a temp file and closed, and only
// then commit() renames them all into place, so a failure in any leaves every target as it was.
// A whole-file render (cmd_render.cpp) and a streamed one (render_stream.cpp) write through
// here; a --path sequence writes each frame on the PNG queue instead (render_path.h).
#pragma once

#include "app/render/frame_outputs.h"
#include "app/render/render_frame.h"
#include "io/atomic_file.h"
#include "io/camera_json.h"
#include "io/json_out.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lookout::app {

class FrameFiles {
 public:
  // `image` as the PNG `out`, and the depth and index files `outputs` asks for, of `data`.
  void writeImages(const std::string& out, const OutImage& image, const FrameOutputs& outputs,
                   const FrameData& data);
  // --stats: `stats` as pretty JSON; nothing for an empty `path`.
  void writeStats(const std::string& path, const io::Json& stats);
  // --camera-out: nothing for an empty `path`.
  void writeCamera(const std::string& path, const io::CameraRecord& record);
  // Renames every file written into place, the PNG first.
  void commit();
  // What each depth or index file holds, one line each ("depth   d.png (16-bit, ...").
  const std::vector<std::string>& lines() const { return extras_.lines; }

 private:
  std::optional<io::OutputFile> png_, stats_;
  PendingOutputs extras_;
  std::unique_ptr<io::OutputFile> camera_;
};

}  // namespace lookout::app
