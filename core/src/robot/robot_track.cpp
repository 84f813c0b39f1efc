#include "handloco/robot/robot_track.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "handloco/io/input_error.hpp"
#include "handloco/io/text_line_reader.hpp"

namespace handloco {
namespace {

constexpr std::array<std::string_view, 15> kColumns = {"t_s",    "x",      "y",      "z",      "qx",
                                                       "qy",     "qz",     "qw",     "tool_x", "tool_y",
                                                       "tool_z", "tool_qx", "tool_qy", "tool_qz", "tool_qw"};
constexpr std::string_view kLayout = "t_s,x,y,z,qx,qy,qz,qw[,tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw]";

// Seven cells from `first`: a position and a unit quaternion (normalised).
Pose read_pose(const TextLineReader& reader, std::span<const std::string_view> cells, std::size_t first) {
  std::array<double, 7> v{};
  for (std::size_t i = 0; i < 7; ++i) {
    const auto value = parse_finite_number(cells[first + i]);
    if (!value) {
      reader.fail("column " + std::string(kColumns[first + i]) + ": " + quote_cell(cells[first + i]) +
                  " is not a finite number");
    }
    v[i] = *value;
  }
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    reader.fail("column " + std::string(kColumns[first + 3]) + "..: the quaternion's length is " +
                std::to_string(norm) + ", not 1 (within 1e-3)");
  }
  q.normalize();
  return Pose{Eigen::Vector3d(v[0], v[1], v[2]), q};
}

RobotTrack read_from(TextLineReader& reader) {
  std::size_t columns = 0;
  std::array<std::string_view, 15> cells{};
  std::vector<RobotPose> samples;
  while (reader.next()) {
    const std::string_view line = reader.line();
    if (line.starts_with('#')) continue;
    if (columns == 0) {
      const std::size_t n = split_csv_cells(line, cells);
      const bool known = n == 8 || n == 15;
      for (std::size_t i = 0; known && i < n; ++i) {
        if (cells[i] != kColumns[i]) {
          reader.fail("header column " + std::to_string(i + 1) + " is " + quote_cell(cells[i]) + ", expected " +
                      std::string(kColumns[i]) + " (" + std::string(kLayout) + ")");
        }
      }
      if (!known) reader.fail("header has " + std::to_string(n) + " columns, expected 8 or 15 (" + std::string(kLayout) + ")");
      columns = n;
      continue;
    }
    std::span<std::string_view> row(cells.data(), columns);
    reader.split_exactly(row, "row", kLayout);
    const auto t_s = parse_finite_number(row[0]);
    if (!t_s || *t_s < 0.0) reader.fail("column t_s: " + quote_cell(row[0]) + " is not a time >= 0 in seconds");
    RobotPose pose;
    pose.stamp_ns = static_cast<std::int64_t>(std::llround(*t_s * 1e9));
    if (!samples.empty() && pose.stamp_ns <= samples.back().stamp_ns) {
      reader.fail("column t_s: " + quote_cell(row[0]) + " does not come after the row before (times must increase)");
    }
    pose.base = read_pose(reader, row, 1);
    if (columns == 15) pose.tool = read_pose(reader, row, 8);
    samples.push_back(pose);
  }
  if (columns == 0) throw InputError(reader.display_name(), 0, "no header line (" + std::string(kLayout) + ")");
  if (samples.empty()) throw InputError(reader.display_name(), 0, "no samples after the header");
  if (reader.unterminated()) reader.fail("the last line ends without a line end (the file was cut short?)");
  return RobotTrack::from_samples(std::move(samples), columns == 15);
}

}  // namespace

RobotTrack RobotTrack::from_samples(std::vector<RobotPose> samples, bool has_tool) {
  RobotTrack track;
  track.samples_ = std::move(samples);
  track.has_tool_ = has_tool;
  return track;
}

RobotTrack RobotTrack::read(const std::filesystem::path& path) {
  TextLineReader reader(path);
  return read_from(reader);
}

RobotTrack RobotTrack::read(std::istream& in, const std::string& display_name) {
  TextLineReader reader(in, display_name);
  return read_from(reader);
}

const RobotPose* RobotTrack::at(std::int64_t session_ns) const {
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), session_ns,
                                      [](std::int64_t t, const RobotPose& p) { return t < p.stamp_ns; });
  if (after == samples_.begin()) return nullptr;
  return &*(after - 1);
}

RobotPose robot_to_world(const RobotPose& in_map, MapAxes axes) {
  const Pose c = world_from_map(axes);
  const auto to_world = [&c](const Pose& p) {
    return Pose{c.orientation * p.position + c.position, (c.orientation * p.orientation).normalized()};
  };
  RobotPose out = in_map;
  out.base = to_world(in_map.base);
  if (in_map.tool) out.tool = to_world(*in_map.tool);
  return out;
}

RobotTrackLink::RobotTrackLink(RobotTrack track, std::string path, MapAxes axes, double stale_ms)
    : track_(std::move(track)), path_(std::move(path)), axes_(axes), stale_ms_(stale_ms) {}

std::optional<RobotObservation> RobotTrackLink::observe(std::int64_t session_ns) {
  const RobotPose* pose = track_.at(session_ns);
  if (!pose) return std::nullopt;
  RobotObservation seen;
  seen.pose = robot_to_world(*pose, axes_);
  seen.age_s = static_cast<double>(session_ns - pose->stamp_ns) * 1e-9;
  seen.stale = seen.age_s * 1e3 > stale_ms_;
  return seen;
}

}  // namespace handloco
