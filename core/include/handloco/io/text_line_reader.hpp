#pragma once
// Line-by-line reading of the text formats handloco reads (capture CSV v1 and
// the importers' CSVs): one reused line buffer, so memory does not grow with
// the file, and every error names `file:line`.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace handloco {

class TextLineReader {
 public:
  // Throws InputError naming the file if it does not exist or cannot be read.
  explicit TextLineReader(const std::filesystem::path& path);
  // Reads from a stream the caller keeps alive; display_name is the "file" of errors.
  TextLineReader(std::istream& in, std::string display_name);

  TextLineReader(TextLineReader&&) noexcept = default;
  TextLineReader& operator=(TextLineReader&&) noexcept = default;
  TextLineReader(const TextLineReader&) = delete;
  TextLineReader& operator=(const TextLineReader&) = delete;

  // Advances to the next line (without its `\n` or `\r\n`, and without a UTF-8
  // byte-order mark on the first line); false at the end. Empty lines are
  // allowed only at the end of the file (an editor's final newline): one
  // inside the data throws.
  bool next();
  // Advances to the next line, empty or not (same line-end and BOM handling); false at the end.
  bool next_any();
  std::string_view line() const { return line_; }
  // True when the current line ended at the end of the file, not at a line end:
  // a writer that ends every line was cut short there.
  bool unterminated() const { return unterminated_; }
  // 1-based number of the current line.
  std::int64_t line_number() const { return line_number_; }
  const std::string& display_name() const { return display_name_; }

  // InputError at the current line.
  [[noreturn]] void fail(const std::string& what) const;

  // Splits the current line at commas into exactly cells.size() cells (see
  // split_csv_cells); another count fails with "<kind> has N fields, expected
  // K (<layout>)", kind being e.g. "row" or "header".
  void split_exactly(std::span<std::string_view> cells, std::string_view kind, std::string_view layout) const;

 private:

  std::unique_ptr<std::ifstream> owned_;
  std::istream* in_ = nullptr;
  std::string display_name_;
  std::string line_;
  std::int64_t line_number_ = 0;
  bool unterminated_ = false;
};

// Splits `line` at commas into `cells` (no quoting: none of the formats uses
// it) and returns the number of cells in the line, which may exceed
// cells.size(); only the first cells.size() are stored.
std::size_t split_csv_cells(std::string_view line, std::span<std::string_view> cells);

// The whole cell as a finite number; nullopt for anything else (empty, text,
// trailing characters, out of range, nan, inf).
std::optional<double> parse_finite_number(std::string_view cell);

// `text`, shortened when long, for quoting a cell in an error message.
std::string quote_cell(std::string_view text);

}  // namespace handloco
