#include "support/gray16_read.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstring>

namespace lookout::test {

Gray16 readGray16(const std::vector<uint8_t>& png) {
  Gray16 g;
  // libpng's simplified API does not give tEXt: its reader with callbacks does.
  png_structp p = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(p);
  struct Cursor {
    const std::vector<uint8_t>* data;
    size_t at;
  } cursor{&png, 0};
  png_set_read_fn(p, &cursor, [](png_structp s, png_bytep out, png_size_t n) {
    auto* c = static_cast<Cursor*>(png_get_io_ptr(s));
    if (c->at + n > c->data->size()) png_error(s, "read past the end");
    std::memcpy(out, c->data->data() + c->at, n);
    c->at += n;
  });
  if (setjmp(png_jmpbuf(p))) {
    png_destroy_read_struct(&p, &info, nullptr);
    ADD_FAILURE() << "libpng failed to read the PNG";
    return g;
  }
  png_read_info(p, info);
  g.width = png_get_image_width(p, info);
  g.height = png_get_image_height(p, info);
  g.bitDepth = png_get_bit_depth(p, info);
  g.colorType = png_get_color_type(p, info);
  std::vector<uint8_t> rows(size_t(g.width) * 2 * g.height);
  std::vector<png_bytep> ptrs(g.height);
  for (uint32_t y = 0; y < g.height; ++y) ptrs[y] = rows.data() + size_t(y) * g.width * 2;
  png_read_image(p, ptrs.data());
  png_read_end(p, info);
  png_textp text = nullptr;
  const int n = png_get_text(p, info, &text, nullptr);
  for (int i = 0; i < n; ++i) g.texts[text[i].key] = text[i].text;
  png_destroy_read_struct(&p, &info, nullptr);
  for (size_t i = 0; i + 1 < rows.size(); i += 2)
    g.values.push_back(uint16_t(rows[i] << 8 | rows[i + 1]));
  return g;
}

}  // namespace lookout::test
