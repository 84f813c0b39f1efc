// compare_images ACTUAL EXPECTED: does a rendered frame match its golden within the tolerance
// the Linux golden tests use (tests/xr/test_xr_graphics.cpp): the same size, a mean absolute
// channel difference of at most 1.0 and at most 1 pixel in 50 differing at all. Prints the
// figures; exit 0 when it matches, 1 when not, 2 when an image cannot be read.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>

#include "handloco/io/utf8_path.hpp"
#include "support/png_reader.hpp"
#include "utf8_arguments.hpp"

int main(int raw_argc, char** raw_argv) {
  handloco::app::Utf8Arguments utf8(raw_argc, raw_argv);  // Windows: the names as typed, not ANSI
  const int argc = utf8.argc();
  char** argv = utf8.argv();
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_images ACTUAL.png EXPECTED.png\n");
    return 2;
  }
  std::optional<handloco::RgbImage> read_actual, read_expected;
  try {
    read_actual = handloco::test::read_png_rgb(handloco::path_from_utf8(argv[1]));
    read_expected = handloco::test::read_png_rgb(handloco::path_from_utf8(argv[2]));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "compare_images: %s\n", error.what());
    return 2;
  }
  const handloco::RgbImage& actual = *read_actual;
  const handloco::RgbImage& expected = *read_expected;
  if (actual.width() != expected.width() || actual.height() != expected.height()) {
    std::printf("sizes differ: %dx%d against %dx%d\n", actual.width(), actual.height(), expected.width(), expected.height());
    return 1;
  }
  int max = 0;
  long differing = 0;
  double sum = 0.0;
  for (int y = 0; y < actual.height(); ++y) {
    for (int x = 0; x < actual.width(); ++x) {
      const handloco::Rgb a = actual.at(x, y), e = expected.at(x, y);
      const int dr = std::abs(a.r - e.r), dg = std::abs(a.g - e.g), db = std::abs(a.b - e.b);
      const int d = std::max({dr, dg, db});
      max = std::max(max, d);
      sum += dr + dg + db;
      differing += d > 0 ? 1 : 0;
    }
  }
  const long pixels = static_cast<long>(actual.width()) * actual.height();
  const double mean = sum / (3.0 * static_cast<double>(pixels));
  const bool same = mean <= 1.0 && differing <= pixels / 50;
  std::printf("%dx%d: %ld of %ld pixels differ, largest channel difference %d, mean %.4f: %s\n", actual.width(),
              actual.height(), differing, pixels, max, mean, same ? "within tolerance" : "NOT within tolerance");
  return same ? 0 : 1;
}
