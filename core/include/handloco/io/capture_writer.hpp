#pragma once
// Writer for capture CSV v1 (docs/capture-format.md).
//
// Rows go to `<path>.partial`; commit() renames that onto `<path>` in one step,
// so a reader never sees a half-written capture at the final path.
//
// If the writer is destroyed without commit() (an exception, a closed app), the
// .partial file is flushed and LEFT IN PLACE: a recording must never lose its
// rows. Recover it by renaming it by hand. For the same reason the constructor
// refuses to start when a .partial from an earlier unfinished recording exists,
// rather than truncating it.
//
// Floats are written in the shortest form that reads back to the same float
// (std::to_chars), so values round-trip exactly; t_ns, labels and flags are
// written verbatim. Cells whose valid bit is clear, a NaN radius and an absent
// head are written empty. The writer does not validate poses (unit quaternions,
// monotonic time): CaptureReader does, on the way back in.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "handloco/io/capture.hpp"

namespace handloco {

class CaptureWriter {
 public:
  // Creates `<path>.partial` and writes metadata and header. Throws InputError
  // naming the file if it cannot be created or a .partial already exists, and
  // std::invalid_argument for metadata that the format cannot carry (a newline
  // in a value, a comma inside a label, a format version other than 1).
  CaptureWriter(const std::filesystem::path& path, const CaptureMetadata& metadata);

  CaptureWriter(CaptureWriter&&) = default;
  CaptureWriter& operator=(CaptureWriter&&) = delete;  // would silently drop the target's rows
  CaptureWriter(const CaptureWriter&) = delete;
  CaptureWriter& operator=(const CaptureWriter&) = delete;
  ~CaptureWriter() = default;  // no commit: the .partial stays (see above)

  // Appends one row (buffered). Throws std::invalid_argument for a label with a
  // comma or line break, std::logic_error after commit(), InputError on a write error.
  void write(const CaptureRow& row);
  // Pushes buffered rows to the OS so a crash loses at most what follows.
  void flush();
  // Flushes, closes and renames the .partial onto the final path (replacing it).
  void commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& partial_path() const { return partial_path_; }
  std::int64_t rows_written() const { return rows_written_; }

  static std::filesystem::path partial_path_for(const std::filesystem::path& path);

 private:
  void check_stream(const char* action);

  std::filesystem::path path_;
  std::filesystem::path partial_path_;
  std::ofstream out_;
  std::string line_;  // reused row buffer
  std::int64_t rows_written_ = 0;
  bool committed_ = false;
};

// Writes a whole capture and commits it.
void write_capture(const std::filesystem::path& path, const CaptureMetadata& metadata,
                   const std::vector<CaptureRow>& rows);

}  // namespace handloco
