// Capture CSV v1 writer. Each row is formatted into one reused buffer with
// std::to_chars (shortest round-trip form) and written in one call.

#include "handloco/io/capture_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "handloco/io/input_error.hpp"

namespace handloco {
namespace {

template <typename Number>
void append_number(std::string& out, Number value) {
  std::array<char, 40> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

bool has_line_break(std::string_view s) { return s.find_first_of("\r\n") != std::string_view::npos; }

// Metadata is one line per key; a line break would end it early and corrupt the file.
void check_metadata_value(std::string_view key, std::string_view value) {
  if (has_line_break(value)) {
    throw std::invalid_argument("capture metadata `" + std::string(key) + "` contains a line break");
  }
}

void append_metadata(std::string& out, std::string_view key, std::string_view value) {
  check_metadata_value(key, value);
  out.append("# ").append(key).append(": ").append(value).push_back('\n');
}

std::string metadata_and_header(const CaptureMetadata& metadata) {
  if (metadata.format_version != kCaptureFormatVersion) {
    throw std::invalid_argument("CaptureWriter writes format version " + std::to_string(kCaptureFormatVersion) +
                                ", not " + std::to_string(metadata.format_version));
  }
  std::string text;
  append_metadata(text, "format", kCaptureFormatName);
  if (metadata.source) append_metadata(text, "source", *metadata.source);
  if (metadata.space) {
    const auto& space = *metadata.space;
    if (space != "local" && space != "stage" && space != "wrist") {
      throw std::invalid_argument("capture space `" + space + "` is not local, stage or wrist");
    }
    append_metadata(text, "space", space);
  }
  if (metadata.units) {
    if (*metadata.units != "m") throw std::invalid_argument("capture units `" + *metadata.units + "` are not `m`");
    append_metadata(text, "units", *metadata.units);
  }
  if (metadata.labels) {
    std::string joined;
    for (const auto& label : *metadata.labels) {
      if (label.empty() || label.find(',') != std::string::npos) {
        throw std::invalid_argument("capture label vocabulary entry `" + label + "` is empty or contains a comma");
      }
      if (!joined.empty()) joined.push_back(',');
      joined.append(label);
    }
    append_metadata(text, "labels", joined);
  }
  for (const auto& [key, value] : metadata.extra) {
    const bool known = key == "format" || key == "source" || key == "space" || key == "units" || key == "labels";
    if (key.empty() || known || key.find(':') != std::string::npos || has_line_break(key)) {
      throw std::invalid_argument("capture metadata key `" + key + "` is empty, reserved or contains `:`");
    }
    append_metadata(text, key, value);
  }
  const auto& columns = capture_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i != 0) text.push_back(',');
    text.append(columns[i]);
  }
  text.push_back('\n');
  return text;
}

}  // namespace

std::filesystem::path CaptureWriter::partial_path_for(const std::filesystem::path& path) {
  auto partial = path;
  partial += ".partial";
  return partial;
}

CaptureWriter::CaptureWriter(const std::filesystem::path& path, const CaptureMetadata& metadata)
    : path_(path), partial_path_(partial_path_for(path)) {
  const std::string preamble = metadata_and_header(metadata);  // validate before touching the disk
  if (std::filesystem::exists(partial_path_)) {
    throw InputError(partial_path_.string(), 0,
                     "exists already (an unfinished recording?); rename or delete it before writing " +
                         path_.string());
  }
  out_.open(partial_path_, std::ios::binary | std::ios::out | std::ios::trunc);
  if (!out_.is_open()) throw InputError(partial_path_.string(), 0, "cannot create capture file for writing");
  out_.write(preamble.data(), static_cast<std::streamsize>(preamble.size()));
  check_stream("writing the header");
}

void CaptureWriter::check_stream(const char* action) {
  if (!out_) throw InputError(partial_path_.string(), 0, std::string(action) + " failed");
}

void CaptureWriter::write(const CaptureRow& row) {
  if (committed_) throw std::logic_error("CaptureWriter::write after commit()");
  if (row.label.find_first_of(",\r\n") != std::string::npos) {
    throw std::invalid_argument("capture label `" + row.label + "` contains a comma or line break");
  }
  const HandFrame& frame = row.frame;
  line_.clear();
  append_number(line_, frame.t_ns);
  line_.push_back(',');
  line_.append(hand_name(frame.hand));
  line_.append(frame.active ? ",1," : ",0,");
  line_.append(row.label);

  if (row.head) {
    const auto& p = row.head->position;
    const auto& q = row.head->orientation;
    for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) {
      line_.push_back(',');
      append_number(line_, v);
    }
  } else {
    line_.append(kCaptureHeadColumns, ',');
  }

  for (std::size_t j = 0; j < kJointCount; ++j) {
    const JointPose& joint = frame.joints[j];
    if (joint.flags > location_flags::kAll) {
      throw std::invalid_argument("capture joint `" + std::string(kJointNames[j]) + "` has flags " +
                                  std::to_string(joint.flags) + " outside 0..15");
    }
    if (joint.position_valid()) {
      for (float v : {joint.position.x(), joint.position.y(), joint.position.z()}) {
        line_.push_back(',');
        append_number(line_, v);
      }
    } else {
      line_.append(3, ',');
    }
    if (joint.orientation_valid()) {
      const auto& q = joint.orientation;
      for (float v : {q.x(), q.y(), q.z(), q.w()}) {
        line_.push_back(',');
        append_number(line_, v);
      }
    } else {
      line_.append(4, ',');
    }
    line_.push_back(',');
    if (!std::isnan(joint.radius)) append_number(line_, joint.radius);
    line_.push_back(',');
    append_number(line_, joint.flags);
  }
  line_.push_back('\n');

  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  check_stream("writing a row");
  ++rows_written_;
}

void CaptureWriter::flush() {
  if (committed_) return;
  out_.flush();
  check_stream("flushing");
}

void CaptureWriter::commit() {
  if (committed_) throw std::logic_error("CaptureWriter::commit called twice");
  out_.flush();
  check_stream("flushing");
  out_.close();
  check_stream("closing");
  // rename within one directory replaces the target atomically (POSIX rename(2)).
  std::error_code error;
  std::filesystem::rename(partial_path_, path_, error);
  if (error) {
    throw InputError(partial_path_.string(), 0, "cannot rename onto " + path_.string() + ": " + error.message());
  }
  committed_ = true;
}

void write_capture(const std::filesystem::path& path, const CaptureMetadata& metadata,
                   const std::vector<CaptureRow>& rows) {
  CaptureWriter writer(path, metadata);
  for (const auto& row : rows) writer.write(row);
  writer.commit();
}

}  // namespace handloco
