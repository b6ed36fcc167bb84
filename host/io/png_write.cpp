#include "io/png_write.h"

#include "io/atomic_file.h"
#include "io/png_encode.h"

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

void onPngWrite(png_structp png, png_bytep data, size_t size) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

void onPngFlush(png_structp) {}

}  // namespace

std::vector<uint8_t> encodePngLibpng(std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
                                     const PngOptions& options) {
  std::vector<uint8_t> out;
  ErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) throw std::runtime_error("libpng out of memory");
  png_infop info = png_create_info_struct(png);
  std::vector<png_const_bytep> rows(height);
  for (uint32_t y = 0; y < height; ++y) rows[y] = rgba.data() + size_t(y) * width * 4;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: " + state.message);
  }
  png_set_write_fn(png, &out, onPngWrite, onPngFlush);
  png_set_compression_level(png, options.zlibLevel);
  // Left unset, libpng picks Z_FILTERED when filters are on and the default strategy otherwise.
  if (options.zlibStrategy != 0) png_set_compression_strategy(png, options.zlibStrategy);
  png_set_filter(png, PNG_FILTER_TYPE_BASE,
                 options.libpngFilters ? options.libpngFilters : PNG_FILTER_NONE);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_rows(png, const_cast<png_bytepp>(rows.data()), height);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::vector<uint8_t> encodePng(std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
                               const PngOptions& options) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0 || width > 0x7fffffffu || height > 0x7fffffffu)
    throw std::invalid_argument("encodePng: a " + size + " image (PNG needs 1..2^31-1 each way)");
  if (rgba.size() < size_t(width) * height * 4)
    throw std::invalid_argument("encodePng: " + std::to_string(rgba.size()) + " bytes for a " +
                                size + " image");
  switch (options.encoder) {
    case PngEncoder::Libdeflate:
      return encodePngLibdeflate(rgba, width, height, options);
    case PngEncoder::ZlibStrips:
      return encodePngZlibStrips(rgba, width, height, options);
    case PngEncoder::Libpng:
      return encodePngLibpng(rgba, width, height, options);
  }
  throw std::invalid_argument("encodePng: unknown encoder " + std::to_string(int(options.encoder)));
}

void writePng(const std::string& path, std::span<const uint8_t> rgba, uint32_t width,
              uint32_t height, const PngOptions& options) {
  std::vector<uint8_t> png;
  try {
    png = encodePng(rgba, width, height, options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("cannot write '" + path + "': " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  // Encoded first, so the temp file exists only for the time of one fwrite.
  writeAtomically(path, [&](std::FILE* f) {
    if (std::fwrite(png.data(), 1, png.size(), f) != png.size())
      throw std::runtime_error("cannot write '" + path + "': short write");
  });
}

namespace {

// The rest of a read that png_image_begin_read_* started; `what` names the source.
PngImage finishRead(png_image& image, const std::string& what) {
  image.format = PNG_FORMAT_RGBA;
  PngImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    png_image_free(&image);
    throw std::runtime_error("cannot read " + what + ": " + image.message);
  }
  return out;
}

}  // namespace

PngImage readPng(const std::string& path) {
  png_image image = {};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw std::runtime_error("cannot read '" + path + "': " + image.message);
  return finishRead(image, "'" + path + "'");
}

PngImage decodePng(std::span<const uint8_t> png, const std::string& what) {
  png_image image = {};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size()))
    throw std::runtime_error("cannot read " + what + ": " + image.message);
  return finishRead(image, what);
}

}  // namespace lookout::io
