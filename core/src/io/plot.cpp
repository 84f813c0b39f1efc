#include "handloco/io/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

// Static functions only: safe to include in one translation unit of a library.
#include <stb/stb_easy_font.h>

namespace handloco::plot {

Rgb palette(std::size_t i) { return kPalette[i % std::size(kPalette)]; }

// ------------------------------------------------------------- primitives

namespace {

bool inside(const ClipRect& clip, int x, int y) { return x >= clip.x0 && x < clip.x1 && y >= clip.y0 && y < clip.y1; }

void stamp(RgbImage& image, int cx, int cy, int thickness, Rgb color, const ClipRect& clip) {
  const int lo = -(thickness - 1) / 2;
  for (int dy = lo; dy < lo + thickness; ++dy) {
    for (int dx = lo; dx < lo + thickness; ++dx) {
      if (inside(clip, cx + dx, cy + dy)) image.set(cx + dx, cy + dy, color);
    }
  }
}

int to_pixel(double v) {
  // Far-off points (a diverged loss) must not overflow the int conversion.
  constexpr double kLimit = 1 << 24;
  return static_cast<int>(std::lround(std::clamp(v, -kLimit, kLimit)));
}

// stb_easy_font takes a mutable char*; it also indexes its tables by (c - 32).
std::string printable(std::string_view text) {
  std::string s(text);
  for (char& c : s) {
    if (c != '\n' && (c < 32 || c > 126)) c = '?';
  }
  return s;
}

struct Quad {
  float x0, y0, x1, y1;
};

// The font's quads for one line of text at (0, 0), scale 1.
std::vector<Quad> glyph_quads(std::string text) {
  std::vector<char> buffer(64 * 24 * (text.size() + 1));  // up to 24 segments a character
  const int quads =
      stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  std::vector<Quad> out;
  out.reserve(static_cast<std::size_t>(quads));
  for (int q = 0; q < quads; ++q) {
    float v[4];  // x, y of vertex 0 and vertex 2 (opposite corners)
    const char* base = buffer.data() + static_cast<std::size_t>(q) * 64;
    std::memcpy(&v[0], base, sizeof(float));
    std::memcpy(&v[1], base + 4, sizeof(float));
    std::memcpy(&v[2], base + 32, sizeof(float));
    std::memcpy(&v[3], base + 36, sizeof(float));
    out.push_back({v[0], v[1], v[2], v[3]});
  }
  return out;
}

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    lines.emplace_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

constexpr int kLineHeight = 12;  // stb_easy_font's line advance
constexpr int kGlyphHeight = 8;  // the drawn part of a capital, descenders aside

}  // namespace

void draw_line(RgbImage& image, double x0, double y0, double x1, double y1, Rgb color, int thickness,
               const ClipRect& clip) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double steps = std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)));
  const int n = static_cast<int>(std::min(steps, 1e5));
  for (int i = 0; i <= n; ++i) {
    const double t = n == 0 ? 0.0 : static_cast<double>(i) / n;
    stamp(image, to_pixel(x0 + t * (x1 - x0)), to_pixel(y0 + t * (y1 - y0)), std::max(thickness, 1), color, clip);
  }
}

int text_width(std::string_view text, int scale) {
  std::string s = printable(text);
  return stb_easy_font_width(s.data()) * scale;
}

int text_height(std::string_view text, int scale) {
  const auto lines = static_cast<int>(split_lines(text).size());
  return ((lines - 1) * kLineHeight + kGlyphHeight) * scale;
}

void draw_text(RgbImage& image, int x, int y, std::string_view text, Rgb color, int scale, Align align) {
  int line_y = y;
  for (const std::string& line : split_lines(text)) {
    const int width = text_width(line, scale);
    const int left = align == Align::Left ? x : align == Align::Center ? x - width / 2 : x - width;
    for (const Quad& q : glyph_quads(printable(line))) {
      image.fill_rect(left + to_pixel(q.x0 * static_cast<float>(scale)),
                      line_y + to_pixel(q.y0 * static_cast<float>(scale)),
                      left + to_pixel(q.x1 * static_cast<float>(scale)),
                      line_y + to_pixel(q.y1 * static_cast<float>(scale)), color);
    }
    line_y += kLineHeight * scale;
  }
}

void draw_text_vertical(RgbImage& image, int cx, int cy, std::string_view text, Rgb color, int scale) {
  // Text space (u right, v down) -> image: x = left + v, y = bottom - u.
  const std::string line = printable(text.substr(0, text.find('\n')));
  const int left = cx - kGlyphHeight * scale / 2;
  const int bottom = cy + text_width(line, scale) / 2;
  for (const Quad& q : glyph_quads(line)) {
    const int u0 = to_pixel(q.x0 * static_cast<float>(scale)), u1 = to_pixel(q.x1 * static_cast<float>(scale));
    const int v0 = to_pixel(q.y0 * static_cast<float>(scale)), v1 = to_pixel(q.y1 * static_cast<float>(scale));
    image.fill_rect(left + v0, bottom - u1, left + v1, bottom - u0, color);
  }
}

void blit(RgbImage& target, const RgbImage& source, int x, int y) {
  for (int sy = 0; sy < source.height(); ++sy) {
    for (int sx = 0; sx < source.width(); ++sx) target.set(x + sx, y + sy, source.at(sx, sy));
  }
}

// ------------------------------------------------------------------ axes

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi) || max_ticks < 2) {
    throw std::invalid_argument("nice_ticks: need finite lo < hi and max_ticks >= 2");
  }
  const double raw = (hi - lo) / (max_ticks - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude * 10.0;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (magnitude * m >= raw * (1.0 - 1e-9)) {
      step = magnitude * m;
      break;
    }
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0;; ++i) {
    double t = first + i * step;
    if (t > hi + step * 1e-9) break;
    if (std::abs(t) < step * 1e-9) t = 0.0;  // no "-0"
    ticks.push_back(t);
  }
  return ticks;
}

std::string format_tick(double value, double step) {
  const int decimals = step > 0 ? std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9) : 0;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// ------------------------------------------------------------ line chart

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // An empty or single-valued range still needs a width to map onto pixels.
  void settle(std::optional<double> fixed_lo, std::optional<double> fixed_hi, double pad) {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (pad > 0 && hi > lo) {
      const double d = (hi - lo) * pad;
      lo -= d;
      hi += d;
    }
    if (fixed_lo) lo = *fixed_lo;
    if (fixed_hi) hi = *fixed_hi;
    if (!(hi > lo)) {
      const double d = std::max(std::abs(lo) * 0.5, 0.5);
      lo -= d;
      hi += d;
    }
  }
};

void dashed_vertical(RgbImage& image, int x, int y0, int y1, Rgb color) {
  for (int y = y0; y < y1; ++y) {
    if ((y - y0) % 10 < 6) image.set(x, y, color);
  }
}

}  // namespace

RgbImage render_line_chart(const LineChart& chart) {
  const int s = std::max(chart.font_scale, 1);
  const int left = 14 * s + 8 * 6 * s + 10;  // y label, tick labels up to 8 characters
  const int right = 20;
  const int top = chart.title.empty() ? 16 : 12 + kLineHeight * s + 8;
  const int bottom = 12 + 2 * kLineHeight * s + 10;
  if (chart.width < left + right + 40 || chart.height < top + bottom + 40) {
    throw std::invalid_argument("render_line_chart: " + std::to_string(chart.width) + " x " +
                                std::to_string(chart.height) + " is too small for the axes and labels");
  }
  Range xr, yr;
  for (const Series& series : chart.series) {
    if (series.x.size() != series.y.size()) {
      throw std::invalid_argument("render_line_chart: series \"" + series.name + "\" has " +
                                  std::to_string(series.x.size()) + " x values and " +
                                  std::to_string(series.y.size()) + " y values");
    }
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (std::isfinite(series.x[i]) && std::isfinite(series.y[i])) {
        xr.add(series.x[i]);
        yr.add(series.y[i]);
      }
    }
  }
  xr.settle(chart.x_min, chart.x_max, 0.0);
  yr.settle(chart.y_min, chart.y_max, 0.05);

  RgbImage image(chart.width, chart.height);
  const ClipRect plot{left, top, chart.width - right, chart.height - bottom};
  const auto px = [&](double x) { return plot.x0 + (x - xr.lo) / (xr.hi - xr.lo) * (plot.x1 - 1 - plot.x0); };
  const auto py = [&](double y) { return plot.y1 - 1 - (y - yr.lo) / (yr.hi - yr.lo) * (plot.y1 - 1 - plot.y0); };

  // Grid and ticks.
  const int tick_len = 5;
  const std::vector<double> yt = nice_ticks(yr.lo, yr.hi, std::max(2, (plot.y1 - plot.y0) / (30 * s)));
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : yr.hi - yr.lo;
  for (double t : yt) {
    const int y = to_pixel(py(t));
    for (int x = plot.x0; x < plot.x1; ++x) image.set(x, y, colors::kLightGrey);
    image.fill_rect(plot.x0 - tick_len, y, plot.x0, y + 1, colors::kBlack);
    draw_text(image, plot.x0 - tick_len - 4, y - kGlyphHeight * s / 2, format_tick(t, ystep), colors::kBlack, s,
              Align::Right);
  }
  const std::vector<double> xt = nice_ticks(xr.lo, xr.hi, std::max(2, (plot.x1 - plot.x0) / (70 * s)));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : xr.hi - xr.lo;
  for (double t : xt) {
    const int x = to_pixel(px(t));
    for (int y = plot.y0; y < plot.y1; ++y) image.set(x, y, colors::kLightGrey);
    image.fill_rect(x, plot.y1, x + 1, plot.y1 + tick_len, colors::kBlack);
    draw_text(image, x, plot.y1 + tick_len + 4, format_tick(t, xstep), colors::kBlack, s, Align::Center);
  }

  for (const Marker& m : chart.markers) {
    const int x = to_pixel(px(m.x));
    if (x < plot.x0 || x >= plot.x1) continue;
    dashed_vertical(image, x, plot.y0, plot.y1, m.color);
    // The label on the side with more room, so it stays inside the plot.
    const bool right_half = x > (plot.x0 + plot.x1) / 2;
    if (!m.label.empty()) {
      draw_text(image, right_half ? x - 4 : x + 4, plot.y0 + 4, m.label, m.color, s,
                right_half ? Align::Right : Align::Left);
    }
  }

  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const Series& series = chart.series[i];
    const Rgb color = series.color.value_or(palette(i));
    if (series.points) {
      for (std::size_t k = 0; k < series.x.size(); ++k) {
        if (!std::isfinite(series.x[k]) || !std::isfinite(series.y[k])) continue;
        stamp(image, to_pixel(px(series.x[k])), to_pixel(py(series.y[k])), series.thickness + 2, color, plot);
      }
      continue;
    }
    for (std::size_t k = 0; k + 1 < series.x.size(); ++k) {
      draw_line(image, px(series.x[k]), py(series.y[k]), px(series.x[k + 1]), py(series.y[k + 1]), color,
                series.thickness, plot);
    }
    if (series.x.size() == 1) {
      stamp(image, to_pixel(px(series.x[0])), to_pixel(py(series.y[0])), series.thickness + 2, color, plot);
    }
  }

  // Axes on top of the data, then labels and the legend.
  image.fill_rect(plot.x0 - 1, plot.y0, plot.x0, plot.y1 + 1, colors::kBlack);
  image.fill_rect(plot.x0 - 1, plot.y1, plot.x1, plot.y1 + 1, colors::kBlack);
  if (!chart.title.empty()) draw_text(image, chart.width / 2, 10, chart.title, colors::kBlack, s, Align::Center);
  draw_text(image, (plot.x0 + plot.x1) / 2, chart.height - 10 - kGlyphHeight * s, chart.x_label, colors::kBlack, s,
            Align::Center);
  draw_text_vertical(image, 6 + kGlyphHeight * s / 2, (plot.y0 + plot.y1) / 2, chart.y_label, colors::kBlack, s);

  int legend_width = 0, entries = 0;
  for (const Series& series : chart.series) {
    if (series.name.empty()) continue;
    legend_width = std::max(legend_width, text_width(series.name, s));
    ++entries;
  }
  if (entries > 0) {
    const int swatch = 12 * s, pad = 6, row = kLineHeight * s + 4;
    const int box_w = pad * 3 + swatch + legend_width, box_h = pad * 2 + entries * row - 4;
    const int bx = chart.legend_at_left ? plot.x0 + 8 : plot.x1 - box_w - 8, by = plot.y0 + 8;
    image.fill_rect(bx, by, bx + box_w, by + box_h, colors::kWhite);
    image.fill_rect(bx, by, bx + box_w, by + 1, colors::kGrey);
    image.fill_rect(bx, by + box_h - 1, bx + box_w, by + box_h, colors::kGrey);
    image.fill_rect(bx, by, bx + 1, by + box_h, colors::kGrey);
    image.fill_rect(bx + box_w - 1, by, bx + box_w, by + box_h, colors::kGrey);
    int y = by + pad;
    for (std::size_t i = 0; i < chart.series.size(); ++i) {
      const Series& series = chart.series[i];
      if (series.name.empty()) continue;
      const Rgb color = series.color.value_or(palette(i));
      const int mid = y + kGlyphHeight * s / 2;
      image.fill_rect(bx + pad, mid - 1, bx + pad + swatch, mid + 2, color);
      draw_text(image, bx + pad * 2 + swatch, y, series.name, colors::kBlack, s);
      y += row;
    }
  }
  return image;
}

// ------------------------------------------------------------- heat map

namespace {

Rgb mix(Rgb a, Rgb b, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const auto channel = [t](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(u + (v - u) * t));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

void check_grid(std::size_t rows, std::size_t columns, const std::vector<std::vector<double>>& values) {
  bool ok = values.size() == rows;
  for (const auto& row : values) ok = ok && row.size() == columns;
  if (!ok) throw std::invalid_argument("render_heat_map: shade is not rows x columns");
}

}  // namespace

RgbImage render_heat_map(const HeatMap& map) {
  const std::size_t rows = map.row_names.size(), cols = map.column_names.size();
  if (rows == 0 || cols == 0) throw std::invalid_argument("render_heat_map: no rows or no columns");
  check_grid(rows, cols, map.shade);
  if (!map.cell_text.empty()) {
    bool ok = map.cell_text.size() == rows;
    for (const auto& row : map.cell_text) ok = ok && row.size() == cols;
    if (!ok) throw std::invalid_argument("render_heat_map: cell_text is not rows x columns");
  }
  const int s = std::max(map.font_scale, 1);
  const int cell = std::max(map.cell_size, 20);
  int name_width = 0;
  for (const std::string& name : map.row_names) name_width = std::max(name_width, text_width(name, s));
  const int left = 12 + kGlyphHeight * s + 12 + name_width + 10;
  const int top = map.title.empty() ? 16 : 14 + kLineHeight * s + 10;
  const int grid_w = cell * static_cast<int>(cols), grid_h = cell * static_cast<int>(rows);
  const int note_h = map.note.empty() ? 0 : kLineHeight * s + 8;
  const int width = std::max(left + grid_w + 20, text_width(map.title, s) + 20);
  const int height = top + grid_h + 8 + kLineHeight * s + 6 + kLineHeight * s + 10 + note_h;

  RgbImage image(width, height);
  if (!map.title.empty()) draw_text(image, width / 2, 14, map.title, colors::kBlack, s, Align::Center);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const int x0 = left + static_cast<int>(c) * cell, y0 = top + static_cast<int>(r) * cell;
      const double t = std::clamp(std::isfinite(map.shade[r][c]) ? map.shade[r][c] : 0.0, 0.0, 1.0);
      image.fill_rect(x0, y0, x0 + cell, y0 + cell, mix(colors::kWhite, map.full, t));
      if (!map.cell_text.empty()) {
        const std::string& text = map.cell_text[r][c];
        const Rgb ink = t > 0.5 ? colors::kWhite : colors::kBlack;
        draw_text(image, x0 + cell / 2, y0 + (cell - text_height(text, s)) / 2, text, ink, s, Align::Center);
      }
    }
  }
  // Grid lines over the cells.
  for (std::size_t r = 0; r <= rows; ++r) {
    const int y = top + static_cast<int>(r) * cell;
    image.fill_rect(left, y, left + grid_w + 1, y + 1, colors::kGrey);
  }
  for (std::size_t c = 0; c <= cols; ++c) {
    const int x = left + static_cast<int>(c) * cell;
    image.fill_rect(x, top, x + 1, top + grid_h + 1, colors::kGrey);
  }
  for (std::size_t r = 0; r < rows; ++r) {
    draw_text(image, left - 10, top + static_cast<int>(r) * cell + (cell - kGlyphHeight * s) / 2, map.row_names[r],
              colors::kBlack, s, Align::Right);
  }
  const int names_y = top + grid_h + 8;
  for (std::size_t c = 0; c < cols; ++c) {
    draw_text(image, left + static_cast<int>(c) * cell + cell / 2, names_y, map.column_names[c], colors::kBlack, s,
              Align::Center);
  }
  draw_text(image, left + grid_w / 2, names_y + kLineHeight * s + 6, map.column_axis, colors::kBlack, s,
            Align::Center);
  draw_text_vertical(image, 12 + kGlyphHeight * s / 2, top + grid_h / 2, map.row_axis, colors::kBlack, s);
  if (!map.note.empty()) {
    draw_text(image, width / 2, height - 8 - kGlyphHeight * s, map.note, colors::kGrey, s, Align::Center);
  }
  return image;
}

RgbImage render_confusion_matrix(const std::vector<std::vector<std::int64_t>>& confusion,
                                 const std::vector<std::string>& classes, const std::string& title) {
  HeatMap map;
  map.title = title;
  map.row_axis = "true class";
  map.column_axis = "predicted class";
  map.row_names = classes;
  map.column_names = classes;
  map.note = "shade and %: share of the true class's frames";
  if (confusion.size() != classes.size()) {
    throw std::invalid_argument("render_confusion_matrix: " + std::to_string(confusion.size()) + " rows for " +
                                std::to_string(classes.size()) + " classes");
  }
  for (const auto& row : confusion) {
    if (row.size() != classes.size()) throw std::invalid_argument("render_confusion_matrix: matrix is not square");
    std::int64_t total = 0;
    for (std::int64_t v : row) total += v;
    std::vector<double> shade;
    std::vector<std::string> text;
    for (std::int64_t v : row) {
      const double share = total > 0 ? static_cast<double>(v) / static_cast<double>(total) : 0.0;
      shade.push_back(share);
      char percent[32];
      std::snprintf(percent, sizeof percent, "%.1f%%", 100.0 * share);
      text.push_back(std::to_string(v) + "\n" + percent);
    }
    map.shade.push_back(std::move(shade));
    map.cell_text.push_back(std::move(text));
  }
  // Wide enough for the longest class name under its column.
  int widest = 0;
  for (const std::string& name : classes) widest = std::max(widest, text_width(name, map.font_scale));
  map.cell_size = std::max(map.cell_size, widest + 20);
  return render_heat_map(map);
}

}  // namespace handloco::plot
