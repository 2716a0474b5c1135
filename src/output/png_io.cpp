// PNG pictures through libpng (Debian libpng-dev). Writing goes through an ostream so that the
// atomic temporary-then-rename of common/ applies; errors come back from libpng's longjmp.
#include <png.h>

#include <csetjmp>
#include <fstream>
#include <ostream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "output/output.hpp"

namespace isocurate {
namespace {

void writeToStream(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  out->write(reinterpret_cast<const char*>(data), std::streamsize(n));
  if (!*out) png_error(png, "write failed");
}
void flushStream(png_structp png) { static_cast<std::ostream*>(png_get_io_ptr(png))->flush(); }

void readFromStream(png_structp png, png_bytep data, png_size_t n) {
  auto* in = static_cast<std::istream*>(png_get_io_ptr(png));
  in->read(reinterpret_cast<char*>(data), std::streamsize(n));
  if (in->gcount() != std::streamsize(n)) png_error(png, "file is truncated");
}

}  // namespace

void writePng(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width < 1 || height < 1 || rgb.size() != 3 * std::size_t(width) * height)
    throw InputError(path.string(), "cannot write PNG: pixel buffer does not match the size");
  writeFileAtomically(path, [&](std::ostream& out) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
      png_destroy_write_struct(&png, nullptr);
      throw InputError(path.string(), "cannot write PNG: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw InputError(path.string(), "cannot write PNG (disk full?)");
    }
    png_set_write_fn(png, &out, writeToStream, flushStream);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y)
      png_write_row(png, const_cast<png_bytep>(&rgb[3 * std::size_t(y) * width]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
  });
}

std::vector<std::uint8_t> readPng(const std::filesystem::path& path, int& width, int& height) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open PNG");
  png_byte sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  if (in.gcount() != 8 || png_sig_cmp(sig, 0, 8) != 0) throw InputError(path.string(), "not a PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw InputError(path.string(), "cannot read PNG: out of memory");
  }
  std::vector<std::uint8_t> rgb;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path.string(), "corrupt PNG");
  }
  png_set_read_fn(png, &in, readFromStream);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const int type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  if (depth != 8 || (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGB_ALPHA)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path.string(), "only 8-bit RGB/RGBA PNG is read");
  }
  if (type == PNG_COLOR_TYPE_RGB_ALPHA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  width = int(png_get_image_width(png, info)), height = int(png_get_image_height(png, info));
  rgb.resize(3 * std::size_t(width) * height);
  for (int y = 0; y < height; ++y) png_read_row(png, &rgb[3 * std::size_t(y) * width], nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return rgb;
}

}  // namespace isocurate
