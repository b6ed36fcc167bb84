#include "io/png_write.h"

#include "io/atomic_file.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

namespace lookout::io {

namespace {

// libpng reports errors through longjmp by default; turn them into a message we can throw
// after the jump, outside libpng's frames.
struct ErrorState {
  std::string message;
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  state->message = msg ? msg : "unknown libpng error";
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

void encode(std::FILE* f, std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
            const PngOptions& options, const std::string& path) {
  ErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) throw std::runtime_error("cannot write '" + path + "': libpng out of memory");
  png_infop info = png_create_info_struct(png);
  std::vector<png_const_bytep> rows(height);
  for (uint32_t y = 0; y < height; ++y) rows[y] = rgba.data() + size_t(y) * width * 4;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("cannot write '" + path + "': " + state.message);
  }
  png_init_io(png, f);
  png_set_compression_level(png, options.zlibLevel);
  // No filter: at level 1 filtering costs more time than it saves bytes on these images.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_rows(png, const_cast<png_bytepp>(rows.data()), height);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
}

}  // namespace

void writePng(const std::string& path, std::span<const uint8_t> rgba, uint32_t width,
              uint32_t height, const PngOptions& options) {
  if (rgba.size() < size_t(width) * height * 4)
    throw std::invalid_argument("writePng: " + std::to_string(rgba.size()) + " bytes for a " +
                                std::to_string(width) + "x" + std::to_string(height) + " image");
  writeAtomically(path, [&](std::FILE* f) { encode(f, rgba, width, height, options, path); });
}

PngImage readPng(const std::string& path) {
  png_image image = {};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw std::runtime_error("cannot read '" + path + "': " + image.message);
  image.format = PNG_FORMAT_RGBA;
  PngImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    png_image_free(&image);
    throw std::runtime_error("cannot read '" + path + "': " + image.message);
  }
  return out;
}

}  // namespace lookout::io
