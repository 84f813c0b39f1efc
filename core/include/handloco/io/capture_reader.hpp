#pragma once
// Streaming reader for capture CSV v1 (docs/capture-format.md).
//
// Recordings can be hours long, so the reader holds one line at a time: next()
// reuses its line buffer and the caller's row, and parses cells in place. Any
// deviation from the contract throws InputError("file:line: what") at the first
// bad line; nothing is guessed or skipped.

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/io/capture.hpp"
#include "handloco/io/text_line_reader.hpp"

namespace handloco {

class CaptureReader {
 public:
  // Opens the file and reads metadata and header; throws InputError naming the
  // file if it cannot be opened or its start is not a v1 capture.
  explicit CaptureReader(const std::filesystem::path& path);
  // Reads from a stream the caller keeps alive; display_name is the "file" of errors.
  CaptureReader(std::istream& in, std::string display_name);

  CaptureReader(CaptureReader&&) noexcept = default;
  CaptureReader& operator=(CaptureReader&&) noexcept = default;
  CaptureReader(const CaptureReader&) = delete;
  CaptureReader& operator=(const CaptureReader&) = delete;

  // Reads the next data row into `row` (every field is overwritten); false at
  // end of file. Throws InputError on a bad row.
  bool next(CaptureRow& row);

  // A file whose last line has no line end was cut short (the writer ends
  // every line): by default next() reports it as an error. With salvage on,
  // next() drops that line, ends the data there, and counts it in
  // dropped_rows(): every complete row before it is kept.
  void set_salvage(bool salvage) { salvage_ = salvage; }
  std::int64_t dropped_rows() const { return dropped_rows_; }

  const CaptureMetadata& metadata() const { return metadata_; }
  // 1-based number of the line last read (the header right after construction).
  std::int64_t line() const { return lines_.line_number(); }
  const std::string& display_name() const { return lines_.display_name(); }

 private:
  void read_metadata_and_header();
  void parse_metadata_line(std::string_view text);
  void check_header();
  void parse_row(CaptureRow& row);
  void parse_joint(std::size_t first_column, bool hand_active, JointPose& joint);
  void parse_head(CaptureRow& row);
  [[noreturn]] void fail(const std::string& what) const;

  std::unique_ptr<std::ifstream> owned_stream_;  // set when constructed from a path
  TextLineReader lines_;
  CaptureMetadata metadata_;
  bool salvage_ = false;
  std::int64_t dropped_rows_ = 0;
  std::array<std::string_view, kCaptureColumnCount> cells_{};
  // Per hand (index by Hand): last t_ns and its line, to reject time going backwards.
  std::array<std::int64_t, 2> last_t_ns_{};
  std::array<std::int64_t, 2> last_t_line_{};  // 0: no row of that hand yet
};

// Reads a whole (small) capture into memory.
std::vector<CaptureRow> read_capture(const std::filesystem::path& path);

}  // namespace handloco
