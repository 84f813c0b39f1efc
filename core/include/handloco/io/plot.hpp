#pragma once
// Small plotting for reports: line charts with axes, ticks, labels and a
// legend; heat maps with a number in every cell (the confusion matrix); the
// drawing primitives beneath them. Text is stb_easy_font's segment font,
// scaled by whole pixels. Everything draws into an RgbImage (png.hpp), and the
// same input always gives the same pixels.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "handloco/io/png.hpp"

namespace handloco::plot {

// ------------------------------------------------------------- primitives

// A few colours that stay apart on white (matplotlib's first "tab10" ones).
inline constexpr Rgb kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                                   {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127}};
Rgb palette(std::size_t i);  // kPalette, cycled

// Only pixels inside [x0, x1) x [y0, y1) are drawn.
struct ClipRect {
  int x0 = 0, y0 = 0, x1 = 1 << 30, y1 = 1 << 30;
};

// A straight line `thickness` pixels wide between two pixel-space points.
void draw_line(RgbImage& image, double x0, double y0, double x1, double y1, Rgb color, int thickness = 1,
               const ClipRect& clip = {});

enum class Align { Left, Center, Right };

// Printable ASCII (anything else shows as '?'), '\n' starts a new line.
// `scale` multiplies the font's pixels (scale 1: about 6 x 12 pixels a character).
int text_width(std::string_view text, int scale = 1);
int text_height(std::string_view text, int scale = 1);
// (x, y) is the top of the text; x is its left end, centre or right end by `align`.
void draw_text(RgbImage& image, int x, int y, std::string_view text, Rgb color, int scale = 1,
               Align align = Align::Left);
// Rotated a quarter turn anticlockwise (reads bottom to top), centred on (cx, cy).
void draw_text_vertical(RgbImage& image, int cx, int cy, std::string_view text, Rgb color, int scale = 1);

// Copies `source` into `target` with its top-left corner at (x, y), clipped.
void blit(RgbImage& target, const RgbImage& source, int x, int y);

// ------------------------------------------------------------------ axes

// "Nice" tick positions (1, 2 or 5 times a power of ten apart) covering
// [lo, hi] with at most max_ticks ticks; lo < hi, both finite, max_ticks >= 2.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);
// A tick's label with as many decimals as the tick spacing needs ("0.25", "40").
std::string format_tick(double value, double step);

// ------------------------------------------------------------ line chart

struct Series {
  Series() = default;
  Series(std::string series_name, std::vector<double> xs, std::vector<double> ys, std::optional<Rgb> series_color = {},
         int line_thickness = 2)
      : name(std::move(series_name)), x(std::move(xs)), y(std::move(ys)), color(series_color),
        thickness(line_thickness) {}

  std::string name;  // in the legend; empty: left out of it
  std::vector<double> x;
  std::vector<double> y;  // as long as x; a non-finite point breaks the line
  std::optional<Rgb> color;  // default: palette(index of the series)
  int thickness = 2;
  // A scatter: a square dot (thickness + 2 pixels wide) at every finite point and
  // no line, for events along a curve (a replay's collisions and homes).
  bool points = false;
};

// A dashed vertical line across the plot, e.g. the epoch a model was kept from.
struct Marker {
  double x = 0.0;
  std::string label;
  Rgb color = colors::kGrey;
};

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  std::vector<Marker> markers;
  // Axis ranges; unset: the data's range (y padded by 5 %).
  std::optional<double> x_min, x_max, y_min, y_max;
  int width = 900;
  int height = 520;
  int font_scale = 2;
  bool legend_at_left = false;  // the legend's box in the top-left corner (default: top-right)
};

// Throws std::invalid_argument for a series whose x and y differ in length or
// a size too small for the margins.
RgbImage render_line_chart(const LineChart& chart);

// ------------------------------------------------------------- heat map

struct HeatMap {
  std::string title;
  std::string row_axis;     // e.g. "true class"
  std::string column_axis;  // e.g. "predicted class"
  std::vector<std::string> row_names;
  std::vector<std::string> column_names;
  // [row][column] in 0..1: white at 0, full colour at 1 (clamped).
  std::vector<std::vector<double>> shade;
  // [row][column] text drawn in the cell ('\n' for several lines); may be empty.
  std::vector<std::vector<std::string>> cell_text;
  std::string note;  // a line under the chart, e.g. what the shade means
  int cell_size = 140;
  int font_scale = 2;
  Rgb full = {8, 48, 107};
};

// Throws std::invalid_argument unless shade (and cell_text, if not empty) is
// row_names.size() x column_names.size().
RgbImage render_heat_map(const HeatMap& map);

// A confusion matrix (rows true class, columns predicted) as a heat map: each
// cell shows its count and its share of the row, shaded by that share.
RgbImage render_confusion_matrix(const std::vector<std::vector<std::int64_t>>& confusion,
                                 const std::vector<std::string>& classes, const std::string& title);

}  // namespace handloco::plot
