#include "support/png_reader.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace handloco::test {

RgbImage read_png_rgb(const std::filesystem::path& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(path.string().c_str(), &width, &height, &channels, 3);
  if (data == nullptr) throw std::runtime_error(path.string() + ": cannot read PNG");
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const stbi_uc* p = data + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
      image.set(x, y, Rgb{p[0], p[1], p[2]});
    }
  }
  stbi_image_free(data);
  return image;
}

}  // namespace handloco::test
