#include "handloco/io/png.hpp"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

#include "handloco/io/atomic_file.hpp"
#include "handloco/io/input_error.hpp"

// Static functions: no symbol of ours can clash with Debian's libstb or a
// consumer's own copy of stb_image_write.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO  // we write through AtomicOutputFile, never by file name
#include <stb/stb_image_write.h>

namespace handloco {

RgbImage::RgbImage(int width, int height, Rgb background) : width_(width), height_(height) {
  constexpr int kMaxSide = 16384;
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
    throw std::invalid_argument("RgbImage: size " + std::to_string(width) + " x " + std::to_string(height) +
                                " outside 1.." + std::to_string(kMaxSide));
  }
  pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  fill_rect(0, 0, width, height, background);
}

Rgb RgbImage::at(int x, int y) const {
  const std::size_t o = offset(x, y);
  return {pixels_[o], pixels_[o + 1], pixels_[o + 2]};
}

void RgbImage::set(int x, int y, Rgb color) {
  if (!contains(x, y)) return;
  const std::size_t o = offset(x, y);
  pixels_[o] = color.r;
  pixels_[o + 1] = color.g;
  pixels_[o + 2] = color.b;
}

void RgbImage::fill_rect(int x0, int y0, int x1, int y1, Rgb color) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::size_t o = offset(x, y);
      pixels_[o] = color.r;
      pixels_[o + 1] = color.g;
      pixels_[o + 2] = color.b;
    }
  }
}

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const RgbImage& image) {
  std::vector<std::uint8_t> png;
  const int ok = stbi_write_png_to_func(append_bytes, &png, image.width(), image.height(), 3, image.bytes().data(),
                                        image.width() * 3);
  // stb fails only when its own allocation fails.
  if (ok == 0 || png.empty()) throw std::bad_alloc();
  return png;
}

void write_png(const RgbImage& image, const std::filesystem::path& path) {
  const std::vector<std::uint8_t> png = encode_png(image);
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace handloco
