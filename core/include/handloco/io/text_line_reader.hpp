#pragma once
// Line-by-line reading of the text formats the importers read (CSV): one
// reused line buffer, so memory does not grow with the file, and every error
// names `file:line`.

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
  std::string_view line() const { return line_; }
  // 1-based number of the current line.
  std::int64_t line_number() const { return line_number_; }
  const std::string& display_name() const { return display_name_; }

  // InputError at the current line.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  bool read_raw();

  std::unique_ptr<std::ifstream> owned_;
  std::istream* in_ = nullptr;
  std::string display_name_;
  std::string line_;
  std::int64_t line_number_ = 0;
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
