#pragma once
// Reading a PNG back as 8-bit RGB, for tests that check rendered or submitted
// frames (stb_image, behind this one file).

#include <filesystem>

#include "handloco/io/png.hpp"

namespace handloco::test {

// The image at `path`, alpha dropped. Throws std::runtime_error when it cannot be read.
RgbImage read_png_rgb(const std::filesystem::path& path);

// A pixel as 0xRRGGBB, for sets and counts of colours.
inline unsigned packed(Rgb p) { return (unsigned{p.r} << 16) | (unsigned{p.g} << 8) | unsigned{p.b}; }

}  // namespace handloco::test
