#include "support/png_reader.hpp"

#include <cstddef>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "handloco/io/utf8_path.hpp"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace handloco::test {

RgbImage read_png_rgb(const std::filesystem::path& path) {
  // The bytes through a stream opened by the path itself (stbi_load takes a char* name, which
  // Windows reads in the ANSI code page: a non-ASCII folder would be lost).
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = bytes.empty() ? nullptr
                                : stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                                        static_cast<int>(bytes.size()), &width, &height, &channels, 3);
  if (data == nullptr) throw std::runtime_error(utf8_of(path) + ": cannot read PNG");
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
