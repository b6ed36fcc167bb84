#include "app/render/frame_files.h"

#include "app/cli/camera_file.h"
#include "io/png_write.h"

#include <cstdio>

namespace lookout::app {

void FrameFiles::writeImages(const std::string& out, const OutImage& image,
                             const FrameOutputs& outputs, const FrameData& data) {
  const std::vector<uint8_t> png = io::encodePng(image.pixels, image.width, image.height);
  png_.emplace(out);
  std::fwrite(png.data(), 1, png.size(), png_->file());
  png_->close();
  extras_ = writeOutputs(outputs, data, 0, 0);
}

void FrameFiles::writeStats(const std::string& path, const io::Json& stats) {
  if (path.empty()) return;
  stats_.emplace(path);
  const std::string text = io::jsonText(stats, io::JsonLayout::Pretty, io::JsonDigits::Shortest);
  std::fprintf(stats_->file(), "%s\n", text.c_str());
  stats_->close();
}

void FrameFiles::writeCamera(const std::string& path, const io::CameraRecord& record) {
  camera_ = writeCameraOut(path, record);
}

void FrameFiles::commit() {
  if (png_) png_->commit();
  extras_.commit();
  if (stats_) stats_->commit();
  if (camera_) camera_->commit();
}

}  // namespace lookout::app
