// Capture CSV v1 reader. The hot path (next -> parse_row) works on string_views
// into one reused line buffer and parses with std::from_chars, so reading a
// long recording costs no allocation per row; only error paths build strings.

#include "handloco/io/capture_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <limits>
#include <system_error>

#include "handloco/io/input_error.hpp"

namespace handloco {
namespace {

constexpr double kUnitQuaternionTolerance = 1e-3;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}


std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 6);
  return std::string(buffer.data(), result.ptr);
}

const std::string& column_name(std::size_t column) { return capture_columns()[column]; }

}  // namespace

CaptureReader::CaptureReader(const std::filesystem::path& path)
    : owned_stream_(std::make_unique<std::ifstream>(path, std::ios::binary)), lines_(*owned_stream_, path.string()) {
  if (!owned_stream_->is_open()) {
    throw InputError(path.string(), 0,
                     std::filesystem::exists(path) ? "cannot open capture file for reading"
                                                   : "capture file does not exist");
  }
  read_metadata_and_header();
}

CaptureReader::CaptureReader(std::istream& in, std::string display_name) : lines_(in, std::move(display_name)) {
  read_metadata_and_header();
}

void CaptureReader::fail(const std::string& what) const { lines_.fail(what); }

void CaptureReader::read_metadata_and_header() {
  const std::string missing_format =
      "missing `# format: " + std::string(kCaptureFormatName) + "` line (it must be the first line)";
  // (A spreadsheet may save a UTF-8 byte-order mark; the line reader drops it.)
  if (!lines_.next_any()) fail("empty file: " + missing_format);
  std::string_view first = lines_.line();
  if (!first.starts_with('#')) fail(missing_format);
  first.remove_prefix(1);
  const auto colon = first.find(':');
  if (colon == std::string_view::npos || trim(first.substr(0, colon)) != "format") fail(missing_format);
  const auto version = trim(first.substr(colon + 1));
  if (version != kCaptureFormatName) {
    fail("unknown format version " + quote_cell(version) + " (this reader reads " + std::string(kCaptureFormatName) +
         ")");
  }
  metadata_.format_version = kCaptureFormatVersion;

  for (;;) {
    if (!lines_.next_any()) fail("no header row after the metadata lines");
    if (!lines_.line().starts_with('#')) break;
    parse_metadata_line(lines_.line().substr(1));
  }
  check_header();
}

void CaptureReader::parse_metadata_line(std::string_view text) {
  const auto colon = text.find(':');
  const auto key = colon == std::string_view::npos ? std::string_view{} : trim(text.substr(0, colon));
  if (key.empty()) fail("metadata line is not `# key: value`");
  const auto value = trim(text.substr(colon + 1));

  auto set_once = [&](std::optional<std::string>& field) {
    if (field) fail("duplicate metadata key " + quote_cell(key));
    field.emplace(value);
  };
  if (key == "format") {
    fail("second `format` metadata line");
  } else if (key == "source") {
    set_once(metadata_.source);
  } else if (key == "space") {
    if (value != "local" && value != "stage" && value != "wrist") {
      fail("unknown space " + quote_cell(value) + " (expected local, stage or wrist)");
    }
    set_once(metadata_.space);
  } else if (key == "units") {
    // Silently reading centimetres as metres would be worse than refusing.
    if (value != "m") fail("unknown units " + quote_cell(value) + " (only `m` is defined)");
    set_once(metadata_.units);
  } else if (key == "labels") {
    if (metadata_.labels) fail("duplicate metadata key `labels`");
    auto& labels = metadata_.labels.emplace();
    std::string_view rest = value;
    for (;;) {
      const auto comma = rest.find(',');
      const auto label = trim(rest.substr(0, comma));
      if (!label.empty()) labels.emplace_back(label);
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  } else {
    metadata_.extra.emplace_back(std::string(key), std::string(value));
  }
}

void CaptureReader::check_header() {
  if (lines_.line().empty()) fail("empty line where the header row was expected");
  const auto count = split_csv_cells(lines_.line(), cells_);
  const auto& expected = capture_columns();
  const auto compared = std::min(count, expected.size());
  for (std::size_t i = 0; i < compared; ++i) {
    if (cells_[i] != expected[i]) {
      fail("header column " + std::to_string(i + 1) + " is " + quote_cell(cells_[i]) + ", expected `" + expected[i] +
           "`");
    }
  }
  if (count < expected.size()) {
    fail("header has " + std::to_string(count) + " columns, expected " + std::to_string(expected.size()) +
         " (first missing: `" + expected[count] + "`)");
  }
  if (count > expected.size()) {
    fail("header has " + std::to_string(count) + " columns, expected " + std::to_string(expected.size()));
  }
}

bool CaptureReader::next(CaptureRow& row) {
  // Empty lines are tolerated only at the very end (an editor's final newline).
  if (!lines_.next()) return false;
  if (lines_.unterminated()) {
    if (salvage_) {
      ++dropped_rows_;
      return false;
    }
    fail("the last line has no line end: the file was cut short (an interrupted recording?); "
         "--salvage keeps every complete row before it and drops this one");
  }
  parse_row(row);
  return true;
}

namespace {

// The parsers below report through `fail`, a callable taking the message.

template <typename Fail>
std::int64_t parse_int64(std::string_view cell, std::size_t column, Fail&& fail) {
  if (cell.empty()) fail("column " + column_name(column) + " is empty (expected an integer)");
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec == std::errc::result_out_of_range) fail("column " + column_name(column) + ": " + quote_cell(cell) + " is out of int64 range");
  if (ec != std::errc() || end != cell.data() + cell.size()) {
    fail("column " + column_name(column) + ": " + quote_cell(cell) + " is not an integer");
  }
  return value;
}

template <typename Real, typename Fail>
Real parse_real(std::string_view cell, std::size_t column, Fail&& fail) {
  Real value = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec == std::errc::result_out_of_range) {
    fail("column " + column_name(column) + ": " + quote_cell(cell) + " is out of range for " +
         (sizeof(Real) == sizeof(float) ? "float" : "double"));
  }
  if (ec != std::errc() || end != cell.data() + cell.size()) {
    fail("column " + column_name(column) + ": " + quote_cell(cell) + " is not a number");
  }
  if (!std::isfinite(value)) fail("column " + column_name(column) + ": " + quote_cell(cell) + " is not finite");
  return value;
}

template <typename Fail>
void check_unit_quaternion(double x, double y, double z, double w, std::size_t qx_column, Fail&& fail) {
  const double norm = std::sqrt(x * x + y * y + z * z + w * w);
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    fail("columns " + column_name(qx_column) + ".." + column_name(qx_column + 3) +
         ": quaternion is not unit length (|q| = " + format_number(norm) + ", must be within 1e-3 of 1)");
  }
}

}  // namespace

void CaptureReader::parse_row(CaptureRow& row) {
  const auto count = split_csv_cells(lines_.line(), cells_);
  if (count != kCaptureColumnCount) {
    fail("row has " + std::to_string(count) + " columns, expected " + std::to_string(kCaptureColumnCount));
  }
  auto fail_here = [this](const std::string& what) { fail(what); };
  HandFrame& frame = row.frame;

  frame.t_ns = parse_int64(cells_[0], 0, fail_here);
  const auto hand = hand_from_name(cells_[1]);
  if (!hand) fail("column hand: unknown hand " + quote_cell(cells_[1]) + " (expected left or right)");
  frame.hand = *hand;
  if (cells_[2] != "0" && cells_[2] != "1") fail("column active: " + quote_cell(cells_[2]) + " is not 0 or 1");
  frame.active = cells_[2] == "1";
  row.label.assign(cells_[3]);  // reuses the label's capacity

  // Both hands interleave, so monotonicity is per hand; equal times are allowed.
  const auto h = static_cast<std::size_t>(frame.hand);
  if (last_t_line_[h] != 0 && frame.t_ns < last_t_ns_[h]) {
    fail("column t_ns: " + std::to_string(frame.t_ns) + " goes backwards for the " + std::string(hand_name(frame.hand)) +
         " hand (it was " + std::to_string(last_t_ns_[h]) + " at line " + std::to_string(last_t_line_[h]) + ")");
  }
  last_t_ns_[h] = frame.t_ns;
  last_t_line_[h] = lines_.line_number();

  parse_head(row);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    parse_joint(capture_joint_first_column(static_cast<Joint>(j)), frame.active, frame.joints[j]);
  }
}

void CaptureReader::parse_head(CaptureRow& row) {
  std::size_t empty = 0;
  std::size_t first_empty = 0;
  for (std::size_t c = kCaptureHeadFirstColumn + kCaptureHeadColumns; c-- > kCaptureHeadFirstColumn;) {
    if (cells_[c].empty()) {
      ++empty;
      first_empty = c;
    }
  }
  if (empty == kCaptureHeadColumns) {
    row.head.reset();
    return;
  }
  if (empty != 0) {
    fail("column " + column_name(first_empty) + " is empty but other head cells are set (give all 7 or none)");
  }
  auto fail_here = [this](const std::string& what) { fail(what); };
  double v[kCaptureHeadColumns];
  for (std::size_t i = 0; i < kCaptureHeadColumns; ++i) {
    v[i] = parse_real<double>(cells_[kCaptureHeadFirstColumn + i], kCaptureHeadFirstColumn + i, fail_here);
  }
  check_unit_quaternion(v[3], v[4], v[5], v[6], kCaptureHeadFirstColumn + 3, fail_here);
  Pose& head = row.head.emplace();
  head.position = Eigen::Vector3d(v[0], v[1], v[2]);
  head.orientation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);  // Eigen takes (w, x, y, z)
}

void CaptureReader::parse_joint(std::size_t first_column, bool hand_active, JointPose& joint) {
  namespace cell = capture_joint_cell;
  auto fail_here = [this](const std::string& what) { fail(what); };
  const auto flags_column = first_column + cell::kFlags;
  const std::string_view flags_cell = cells_[flags_column];

  // An untracked hand may leave every joint cell empty, flags included.
  std::int64_t flags = 0;
  if (!(flags_cell.empty() && !hand_active)) {
    if (flags_cell.empty()) fail("column " + column_name(flags_column) + " is empty (expected an integer in 0..15)");
    const auto [end, ec] = std::from_chars(flags_cell.data(), flags_cell.data() + flags_cell.size(), flags);
    if (ec != std::errc() || end != flags_cell.data() + flags_cell.size() || flags < 0 || flags > 15) {
      fail("column " + column_name(flags_column) + ": " + quote_cell(flags_cell) + " is not an integer in 0..15");
    }
  }
  joint.flags = static_cast<std::uint32_t>(flags);

  // A valid bit promises its cells; a clear bit makes them meaningless, so they are not read.
  auto valid_float = [&](std::size_t offset, const char* bit) {
    const auto column = first_column + offset;
    if (cells_[column].empty()) {
      fail("column " + column_name(column) + " is empty but " + column_name(flags_column) + " has the " + bit +
           " bit set");
    }
    return parse_real<float>(cells_[column], column, fail_here);
  };

  if (joint.position_valid()) {
    joint.position = Eigen::Vector3f(valid_float(cell::kPx, "position-valid"), valid_float(cell::kPy, "position-valid"),
                                     valid_float(cell::kPz, "position-valid"));
  } else {
    joint.position = Eigen::Vector3f::Zero();
  }

  if (joint.orientation_valid()) {
    const float x = valid_float(cell::kQx, "orientation-valid");
    const float y = valid_float(cell::kQy, "orientation-valid");
    const float z = valid_float(cell::kQz, "orientation-valid");
    const float w = valid_float(cell::kQw, "orientation-valid");
    check_unit_quaternion(x, y, z, w, first_column + cell::kQx, fail_here);
    joint.orientation = Eigen::Quaternionf(w, x, y, z);  // Eigen takes (w, x, y, z)
  } else {
    joint.orientation = Eigen::Quaternionf::Identity();
  }

  const auto radius_column = first_column + cell::kRadius;
  joint.radius = cells_[radius_column].empty() ? std::numeric_limits<float>::quiet_NaN()
                                               : parse_real<float>(cells_[radius_column], radius_column, fail_here);
}

std::vector<CaptureRow> read_capture(const std::filesystem::path& path) {
  CaptureReader reader(path);
  std::vector<CaptureRow> rows;
  CaptureRow row;
  while (reader.next(row)) rows.push_back(row);
  return rows;
}

}  // namespace handloco
