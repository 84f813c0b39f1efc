// PNG encoding (decoded back with stb_image), text, axes ticks, line charts
// and the confusion-matrix heat map.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>

#include "handloco/io/input_error.hpp"
#include "handloco/io/plot.hpp"
#include "handloco/io/png.hpp"
#include "support/test_output.hpp"

// The decoder only lives in this test: the library writes PNGs, it never reads them.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

using namespace handloco;

namespace {

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

Decoded decode(const std::vector<std::uint8_t>& png) {
  Decoded d;
  int channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &d.width, &d.height, &channels, 3);
  if (pixels == nullptr) throw std::runtime_error("not a PNG stb_image can read");
  d.rgb.assign(pixels, pixels + static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height) * 3);
  stbi_image_free(pixels);
  return d;
}

std::size_t count(const RgbImage& image, Rgb color) {
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) == color ? 1 : 0;
  }
  return n;
}

// Mean row of the pixels of one colour.
double mean_row(const RgbImage& image, Rgb color) {
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y) == color) {
        sum += y;
        ++n;
      }
    }
  }
  return n ? sum / static_cast<double>(n) : -1.0;
}

std::filesystem::path temp_dir(const std::string& name) { return handloco::test::output_dir(name); }

struct PixelBox {
  int min_x = 1000, max_x = -1, min_y = 1000, max_y = -1;  // max_x < 0: no pixel
};

// The bounding box of the image's black pixels (what the text drew).
PixelBox black_box(const RgbImage& image) {
  PixelBox b;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y) == colors::kBlack) {
        b.min_x = std::min(b.min_x, x), b.max_x = std::max(b.max_x, x);
        b.min_y = std::min(b.min_y, y), b.max_y = std::max(b.max_y, y);
      }
    }
  }
  return b;
}

}  // namespace

TEST(RgbImage, SetsClipsAndFills) {
  RgbImage image(4, 3, colors::kBlack);
  image.set(1, 2, {10, 20, 30});
  image.set(-1, 0, colors::kWhite);  // outside: ignored
  image.set(4, 0, colors::kWhite);
  EXPECT_EQ(image.at(1, 2), (Rgb{10, 20, 30}));
  EXPECT_EQ(count(image, colors::kWhite), 0u);
  image.fill_rect(-5, -5, 2, 2, colors::kWhite);  // clipped to [0, 2) x [0, 2)
  EXPECT_EQ(count(image, colors::kWhite), 4u);
  EXPECT_THROW(RgbImage(0, 5), std::invalid_argument);
}

TEST(Png, RoundTripsEveryPixel) {
  RgbImage image(7, 5);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      image.set(x, y, {static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(50 * y), static_cast<std::uint8_t>(x * y)});
    }
  }
  const std::vector<std::uint8_t> png = encode_png(image);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(std::vector<std::uint8_t>(png.begin(), png.begin() + 8),
            (std::vector<std::uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
  const Decoded d = decode(png);
  EXPECT_EQ(d.width, 7);
  EXPECT_EQ(d.height, 5);
  EXPECT_EQ(d.rgb, image.bytes());
  EXPECT_EQ(encode_png(image), png);  // deterministic
}

TEST(Png, WritesAtomicallyAndReportsFailures) {
  const auto dir = temp_dir("write");
  RgbImage image(3, 3, {1, 2, 3});
  write_png(image, dir / "a.png");
  std::ifstream in(dir / "a.png", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(decode(bytes).rgb, image.bytes());
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png.tmp"));
  EXPECT_THROW(write_png(image, dir / "no_such_dir" / "b.png"), InputError);
}

TEST(Text, DrawsInsideItsBoxAndScales) {
  RgbImage image(200, 60);
  const int w = plot::text_width("Epoch 12", 2), h = plot::text_height("Epoch 12", 2);
  EXPECT_EQ(w, 2 * plot::text_width("Epoch 12", 1));
  EXPECT_GT(w, 8 * 6);
  plot::draw_text(image, 10, 20, "Epoch 12", colors::kBlack, 2);
  const auto [min_x, max_x, min_y, max_y] = black_box(image);
  ASSERT_GE(max_x, 0) << "nothing drawn";
  EXPECT_GE(min_x, 10);
  EXPECT_LT(max_x, 10 + w);
  EXPECT_GE(min_y, 20);
  EXPECT_LT(max_y, 20 + h + 2 * 2);  // a descender may reach below the capitals
  EXPECT_GT(max_x - min_x, w / 2);

  // Right alignment ends where asked; unprintable characters do not crash.
  RgbImage other(200, 60);
  plot::draw_text(other, 150, 5, "a\x01\xff", colors::kBlack, 1, plot::Align::Right);
  EXPECT_GT(count(other, colors::kBlack), 0u);
  EXPECT_EQ(plot::text_width("", 1), 0);
}

TEST(Text, VerticalTextIsTallerThanWide) {
  RgbImage image(60, 200);
  plot::draw_text_vertical(image, 30, 100, "accuracy", colors::kBlack, 2);
  const auto [min_x, max_x, min_y, max_y] = black_box(image);
  ASSERT_GE(max_x, 0);
  EXPECT_GT(max_y - min_y, 3 * (max_x - min_x));
  EXPECT_NEAR((min_y + max_y) / 2.0, 100.0, 6.0);
}

TEST(Ticks, AreNiceAndCoverTheRange) {
  const std::vector<double> t = plot::nice_ticks(0.0, 1.0, 6);
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 0.2 * static_cast<double>(i), 1e-12);
  const std::vector<double> u = plot::nice_ticks(-3.0, 17.0, 5);
  EXPECT_EQ(u, (std::vector<double>{0.0, 5.0, 10.0, 15.0}));
  for (double lo : {-7.3, 0.001, 12.0}) {
    for (double span : {0.003, 1.0, 85.0, 1e6}) {
      const std::vector<double> v = plot::nice_ticks(lo, lo + span, 8);
      ASSERT_GE(v.size(), 1u);
      EXPECT_LE(v.size(), 8u);
      for (double x : v) {
        EXPECT_GE(x, lo - span * 1e-9);
        EXPECT_LE(x, lo + span + span * 1e-9);
      }
      if (v.size() > 1) {
        const double step = v[1] - v[0];
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
            << step;
      }
    }
  }
  EXPECT_THROW(plot::nice_ticks(1.0, 1.0, 5), std::invalid_argument);
  EXPECT_EQ(plot::format_tick(0.25, 0.05), "0.25");
  EXPECT_EQ(plot::format_tick(40.0, 10.0), "40");
  EXPECT_EQ(plot::format_tick(0.6, 0.2), "0.6");
}

TEST(LineChart, DrawsSeriesWhereTheirValuesAre) {
  plot::LineChart chart;
  chart.title = "two lines";
  chart.x_label = "epoch";
  chart.y_label = "value";
  const Rgb low_color{200, 0, 0}, high_color{0, 0, 200};
  chart.series = {{"low", {0, 10}, {0.25, 0.25}, low_color}, {"high", {0, 10}, {0.75, 0.75}, high_color}};
  chart.y_min = 0;
  chart.y_max = 1;
  const RgbImage image = plot::render_line_chart(chart);
  EXPECT_EQ(image.width(), chart.width);
  EXPECT_EQ(image.height(), chart.height);
  EXPECT_GT(count(image, low_color), 200u);
  EXPECT_GT(count(image, high_color), 200u);
  // Image y grows downwards: the higher value sits above, about half the plot height apart.
  EXPECT_LT(mean_row(image, high_color), mean_row(image, low_color) - chart.height / 4.0);
  EXPECT_GT(count(image, colors::kBlack), 500u);  // axes, ticks, labels
  EXPECT_EQ(encode_png(image), encode_png(plot::render_line_chart(chart)));
}

TEST(LineChart, SkipsNonFinitePointsAndRejectsBadInput) {
  plot::LineChart chart;
  chart.series = {{"gap", {0, 1, 2, 3}, {1, NAN, 2, INFINITY}}};
  EXPECT_NO_THROW(plot::render_line_chart(chart));
  chart.series = {{"bad", {0, 1}, {1}}};
  EXPECT_THROW(plot::render_line_chart(chart), std::invalid_argument);
  plot::LineChart tiny;
  tiny.width = 50;
  EXPECT_THROW(plot::render_line_chart(tiny), std::invalid_argument);
  plot::LineChart empty;  // no data at all still gives axes
  EXPECT_NO_THROW(plot::render_line_chart(empty));
}

TEST(LineChart, APointsSeriesIsDotsWithoutALine) {
  plot::LineChart chart;
  const Rgb dot_color{0, 160, 0};
  plot::Series dots("", {1, 5, 9}, {0.5, 0.5, 0.5}, dot_color, 2);  // unnamed: no legend swatch
  dots.points = true;
  chart.series = {dots};
  chart.x_min = 0;
  chart.x_max = 10;
  chart.y_min = 0;
  chart.y_max = 1;
  // Three squares of (thickness + 2)^2 pixels, well inside the plot, and nothing between them.
  EXPECT_EQ(count(plot::render_line_chart(chart), dot_color), 3u * 4 * 4);
  chart.series.front().points = false;
  EXPECT_GT(count(plot::render_line_chart(chart), dot_color), 200u);  // the same data as a line
}

TEST(ConfusionPlot, ShadesBySharePerTrueClass) {
  const std::vector<std::vector<std::int64_t>> confusion{{9, 1, 0}, {0, 10, 0}, {2, 2, 16}};
  const RgbImage image = plot::render_confusion_matrix(confusion, {"fist", "pointing", "unknown"}, "test");
  const Rgb full = plot::HeatMap{}.full;
  // pointing/pointing is 100 %: a cell of the full shade, minus grid and text.
  const std::size_t full_pixels = count(image, full);
  const int cell = plot::HeatMap{}.cell_size;
  EXPECT_GT(full_pixels, static_cast<std::size_t>(cell * cell) * 7 / 10);
  EXPECT_LT(full_pixels, static_cast<std::size_t>(cell * cell));
  // Zero cells stay white; text in dark cells is white, in light ones black.
  EXPECT_GT(count(image, colors::kWhite), static_cast<std::size_t>(cell * cell) * 3);
  std::set<std::tuple<int, int, int>> shades;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb c = image.at(x, y);
      shades.insert({c.r, c.g, c.b});
    }
  }
  EXPECT_GE(shades.size(), 6u);  // 0 %, 10 %, 80 %, 90 %, 100 % and the ink
  EXPECT_THROW(plot::render_confusion_matrix({{1, 2}}, {"a", "b"}, ""), std::invalid_argument);
}

TEST(LineChart, TheLegendGoesLeftWhenAsked) {
  // A named series without a finite point draws only its legend swatch.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Rgb swatch{12, 200, 180};
  plot::LineChart chart;
  chart.series.emplace_back("line", std::vector<double>{0, 1}, std::vector<double>{0, 1});
  chart.series.emplace_back("swatch only", std::vector<double>{0, 1}, std::vector<double>{nan, nan}, swatch);
  chart.x_min = chart.y_min = 0.0;
  chart.x_max = chart.y_max = 1.0;
  const auto swatch_columns = [&](const RgbImage& image) {
    int lo = image.width(), hi = -1;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        if (image.at(x, y) == swatch) lo = std::min(lo, x), hi = std::max(hi, x);
      }
    }
    return std::pair{lo, hi};
  };
  const auto right = swatch_columns(plot::render_line_chart(chart));
  chart.legend_at_left = true;
  const auto left = swatch_columns(plot::render_line_chart(chart));
  ASSERT_GE(right.second, 0);
  ASSERT_GE(left.second, 0);
  EXPECT_GT(right.first, chart.width / 2);
  EXPECT_LT(left.second, chart.width / 2);
}
