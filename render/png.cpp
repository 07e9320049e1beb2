#include "render/png.hpp"

#include <png.h>

#include <cstring>
#include <string>

#include "render/render_error.hpp"

namespace gnplab {

namespace {

[[noreturn]] void pngError(png_structp, png_const_charp message) { throw RenderError(std::string("libpng: ") + message); }
void pngWarning(png_structp, png_const_charp) {}

struct ReadCursor {
  std::span<const std::uint8_t> bytes;
  std::size_t offset = 0;
};

}  // namespace

// libpng reports errors through pngError, which throws: libpng is C, but it is compiled with
// unwinding tables on Debian and the structures are freed by the guards below.
std::vector<std::uint8_t> encodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != 4ull * image.width * image.height) {
    throw RenderError("encodePng: image has no pixels or a wrong buffer size");
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, pngError, pngWarning);
  if (png == nullptr) throw RenderError("libpng: cannot create a write structure");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp& p;
    png_infop& i;
    ~Guard() { png_destroy_write_struct(&p, &i); }
  } guard{png, info};
  if (info == nullptr) throw RenderError("libpng: cannot create an info structure");

  std::vector<std::uint8_t> out;
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t length) {
        auto* v = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(p));
        v->insert(v->end(), data, data + length);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgba.data() + 4ull * image.width * y);
  }
  png_write_end(png, nullptr);
  return out;
}

Image decodePng(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) throw RenderError("not a PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, pngError, pngWarning);
  if (png == nullptr) throw RenderError("libpng: cannot create a read structure");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp& p;
    png_infop& i;
    ~Guard() { png_destroy_read_struct(&p, &i, nullptr); }
  } guard{png, info};
  if (info == nullptr) throw RenderError("libpng: cannot create an info structure");

  ReadCursor cursor{bytes};
  png_set_read_fn(png, &cursor, [](png_structp p, png_bytep data, png_size_t length) {
    auto* c = static_cast<ReadCursor*>(png_get_io_ptr(p));
    if (c->offset + length > c->bytes.size()) png_error(p, "truncated PNG data");
    std::memcpy(data, c->bytes.data() + c->offset, length);
    c->offset += length;
  });
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);

  Image image;
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.resize(4ull * image.width * image.height);
  for (int y = 0; y < image.height; ++y) png_read_row(png, image.rgba.data() + 4ull * image.width * y, nullptr);
  png_read_end(png, nullptr);
  return image;
}

}  // namespace gnplab
