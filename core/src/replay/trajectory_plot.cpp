#include "handloco/replay/trajectory_plot.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "handloco/io/text_line_reader.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/io/plot.hpp"

namespace handloco {
namespace {

template <typename T>
T parse_number(std::string_view text, const std::string& file, std::int64_t line, std::string_view column) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty()) {
    throw InputError(file, line, "column " + std::string(column) + ": '" + std::string(text) + "' is not a number");
  }
  return value;
}

// The columns the plot reads, in the order of kColumns.
constexpr std::array<std::string_view, 11> kColumns = {"t_ns",    "mode",    "view_px", "view_py",   "view_pz", "view_qx",
                                                       "view_qy", "view_qz", "view_qw", "collision", "home"};

// A 0/1 column (TrajectoryWriter writes exactly these).
bool parse_flag(std::string_view text, const std::string& file, std::int64_t line, std::string_view column) {
  if (text == "0" || text == "1") return text == "1";
  throw InputError(file, line, "column " + std::string(column) + ": '" + std::string(text) + "' is not 0 or 1");
}

// Degrees the view has turned away from `start` (the angle of start⁻¹ · q).
double turn_degrees(const Eigen::Quaterniond& start, const Eigen::Quaterniond& q) {
  return start.angularDistance(q) * 180.0 / std::numbers::pi;
}

// One series per mode, NaN where another mode holds, so each stretch is drawn
// in its mode's colour; the point where a stretch begins repeats the previous
// sample so the line has no gaps.
std::vector<plot::Series> by_mode(const std::vector<TrajectorySample>& samples, const std::vector<double>& x,
                                  const std::vector<double>& y, const std::string& prefix) {
  std::vector<plot::Series> series;
  for (Mode mode : {Mode::Fixed, Mode::Translation, Mode::Rotation}) {
    std::vector<double> xs(x.size(), std::nan("")), ys(y.size(), std::nan(""));
    bool any = false;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples[i].mode != mode) continue;
      any = true;
      xs[i] = x[i];
      ys[i] = y[i];
      if (i > 0 && samples[i - 1].mode != mode) {
        xs[i - 1] = x[i - 1];
        ys[i - 1] = y[i - 1];
      }
    }
    if (!any) continue;
    series.emplace_back(prefix + std::string(mode_name(mode)), std::move(xs), std::move(ys), mode_color(mode), 3);
  }
  return series;
}

// Dots at the samples where `flag` holds; none (no series, so no legend entry) where it never does.
void add_event_dots(std::vector<plot::Series>& series, const std::vector<TrajectorySample>& samples,
                    bool TrajectorySample::*flag, const std::vector<double>& x, const std::vector<double>& y,
                    const std::string& name, Rgb color, int thickness) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!(samples[i].*flag)) continue;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
  }
  if (xs.empty()) return;
  plot::Series dots(name, std::move(xs), std::move(ys), color, thickness);
  dots.points = true;
  series.push_back(std::move(dots));
}

// The panels' common width (pixels).
constexpr int kWidth = 900;

// A panel over time (s) at the common width.
plot::LineChart time_chart(std::string title, std::string y_label, std::vector<plot::Series> series, int height) {
  plot::LineChart chart;
  chart.title = std::move(title);
  chart.x_label = "time (s)";
  chart.y_label = std::move(y_label);
  chart.series = std::move(series);
  chart.width = kWidth;
  chart.height = height;
  return chart;
}

}  // namespace

std::vector<TrajectorySample> read_trajectory(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, 0, "cannot open the trajectory");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file, 1, "empty file: expected the trajectory.csv header");
  std::vector<std::string_view> header(split_csv_cells(line, {}));
  split_csv_cells(line, header);
  std::array<std::size_t, kColumns.size()> index{};
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    const auto it = std::find(header.begin(), header.end(), kColumns[c]);
    if (it == header.end()) throw InputError(file, 1, "no column '" + std::string(kColumns[c]) + "' in the header");
    index[c] = static_cast<std::size_t>(it - header.begin());
  }
  // Read where present (a file from before the column has none): header.size() when absent.
  const std::size_t teleport_index = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), std::string_view("teleport")) - header.begin());

  // `header` views `line`: its names are used only above; below, only its size.
  std::vector<TrajectorySample> samples;
  std::vector<std::string_view> fields(header.size());  // reused for every row
  std::int64_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::size_t count = split_csv_cells(line, fields);
    if (count != header.size()) {
      throw InputError(file, number, std::to_string(count) + " fields, the header has " +
                                         std::to_string(header.size()));
    }
    TrajectorySample s;
    s.t_ns = parse_number<std::int64_t>(fields[index[0]], file, number, kColumns[0]);
    const auto mode = mode_from_name(fields[index[1]]);
    if (!mode) throw InputError(file, number, "unknown mode '" + std::string(fields[index[1]]) + "'");
    s.mode = *mode;
    std::array<double, 7> v{};
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = parse_number<double>(fields[index[2 + k]], file, number, kColumns[2 + k]);
    s.view.position = {v[0], v[1], v[2]};
    s.view.orientation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
    s.collision = parse_flag(fields[index[9]], file, number, kColumns[9]);
    s.home = parse_flag(fields[index[10]], file, number, kColumns[10]);
    if (teleport_index < header.size()) s.teleport = parse_flag(fields[teleport_index], file, number, "teleport");
    samples.push_back(s);
  }
  return samples;
}

Rgb mode_color(Mode mode) {
  switch (mode) {
    case Mode::Translation: return plot::kPalette[0];
    case Mode::Rotation: return plot::kPalette[1];
    case Mode::Fixed: break;
  }
  return {150, 150, 150};
}

Rgb collision_color() { return plot::kPalette[3]; }
Rgb home_color() { return plot::kPalette[6]; }
Rgb teleport_color() { return {23, 190, 207}; }  // cyan: no mode, curve or other event uses it

RgbImage render_trajectory_plot(const std::vector<TrajectorySample>& samples, const std::string& title) {
  if (samples.size() < 2) throw std::invalid_argument("a trajectory plot needs at least two samples");
  const std::size_t n = samples.size();
  std::vector<double> t(n), px(n), py(n), pz(n), forward(n), turn(n), mode(n);
  const Eigen::Quaterniond start = samples.front().view.orientation.normalized();
  for (std::size_t i = 0; i < n; ++i) {
    const TrajectorySample& s = samples[i];
    t[i] = static_cast<double>(s.t_ns - samples.front().t_ns) * 1e-9;
    px[i] = s.view.position.x();
    py[i] = s.view.position.y();
    pz[i] = s.view.position.z();
    forward[i] = -s.view.position.z();  // OpenXR: -Z is forward
    turn[i] = turn_degrees(start, s.view.orientation.normalized());
    mode[i] = static_cast<double>(static_cast<int>(s.mode));
  }
  plot::LineChart path;
  path.title = title + ": viewpoint path from above";
  path.x_label = "x (m)";
  path.y_label = "forward, -z (m)";
  path.series = by_mode(samples, px, forward, "");
  // Events on top of the path: where the map held the view, and where the view was sent home.
  add_event_dots(path.series, samples, &TrajectorySample::collision, px, forward, "collision", collision_color(), 4);
  add_event_dots(path.series, samples, &TrajectorySample::home, px, forward, "home", home_color(), 8);
  add_event_dots(path.series, samples, &TrajectorySample::teleport, px, forward, "teleport", teleport_color(), 8);
  path.width = kWidth;
  path.height = 520;

  // Colours apart from the mode colours, so a mode's colour only ever means that mode.
  // (red is the collisions' own colour, so x is brown).
  plot::LineChart position =
      time_chart("viewpoint position", "m",
                 {plot::Series("x", t, px, plot::kPalette[5]), plot::Series("y", t, py, plot::kPalette[2]),
                  plot::Series("z", t, pz, plot::kPalette[4])},
                 360);
  plot::LineChart rotation = time_chart("viewpoint turn from the start", "degrees", by_mode(samples, t, turn, ""), 360);
  rotation.y_min = 0.0;
  plot::LineChart modes =
      time_chart("mode: 0 fixed, 1 translation, 2 rotation", "mode", by_mode(samples, t, mode, ""), 260);
  add_event_dots(modes.series, samples, &TrajectorySample::collision, t, mode, "collision", collision_color(), 4);
  modes.y_min = -0.2;
  modes.y_max = 2.2;
  // A home resets the view: a line across every time panel at that instant.
  for (std::size_t i = 0; i < n; ++i) {
    if (!samples[i].home) continue;
    for (plot::LineChart* chart : {&position, &rotation, &modes}) chart->markers.push_back({t[i], "home", home_color()});
  }
  // So does a teleport.
  for (std::size_t i = 0; i < n; ++i) {
    if (!samples[i].teleport) continue;
    for (plot::LineChart* chart : {&position, &rotation, &modes}) {
      chart->markers.push_back({t[i], "teleport", teleport_color()});
    }
  }

  const std::array<RgbImage, 4> panels = {plot::render_line_chart(path), plot::render_line_chart(position),
                                          plot::render_line_chart(rotation), plot::render_line_chart(modes)};
  int height = 0;
  for (const RgbImage& p : panels) height += p.height();
  RgbImage image(kWidth, height);
  int y = 0;
  for (const RgbImage& p : panels) {
    plot::blit(image, p, 0, y);
    y += p.height();
  }
  return image;
}

}  // namespace handloco
