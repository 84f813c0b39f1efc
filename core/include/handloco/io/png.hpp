#pragma once
// An 8-bit RGB image in memory and its PNG encoding (stb_image_write, a
// private dependency: nothing of stb shows through this header).

#include <cstdint>
#include <filesystem>
#include <vector>

namespace handloco {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

namespace colors {
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kGrey{128, 128, 128};
inline constexpr Rgb kLightGrey{225, 225, 225};
}  // namespace colors

// Row-major, top row first, 3 bytes per pixel. Coordinates: x rightwards, y downwards.
class RgbImage {
 public:
  // Throws std::invalid_argument unless 1 <= width, height <= 16384.
  RgbImage(int width, int height, Rgb background = colors::kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  // Unchecked access (the caller keeps inside contains()).
  Rgb at(int x, int y) const;
  // Writes the pixel when inside the image, ignores it otherwise: drawing code
  // may run off the edge without checking every point.
  void set(int x, int y, Rgb color);
  // Fills [x0, x1) x [y0, y1), clipped to the image.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb color);

  const std::vector<std::uint8_t>& bytes() const { return pixels_; }

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3;
  }
  int width_;
  int height_;
  std::vector<std::uint8_t> pixels_;
};

// The PNG file's bytes (8-bit RGB, deterministic: same image -> same bytes).
std::vector<std::uint8_t> encode_png(const RgbImage& image);

// Writes the PNG through <path>.tmp and a rename (atomic_file.hpp): the path
// holds the complete image or what it held before. Throws InputError naming
// the file if it cannot be written.
void write_png(const RgbImage& image, const std::filesystem::path& path);

}  // namespace handloco
