// Line reading and cell parsing shared by the capture reader and the CSV importers.

#include "handloco/io/text_line_reader.hpp"

#include <charconv>
#include <cmath>
#include <istream>
#include <system_error>

#include "handloco/io/input_error.hpp"

namespace handloco {

namespace {
constexpr std::size_t kMaxQuotedCell = 60;  // keeps a garbage line from flooding the message
}  // namespace

TextLineReader::TextLineReader(const std::filesystem::path& path)
    : owned_(std::make_unique<std::ifstream>(path, std::ios::binary)), display_name_(path.string()) {
  if (std::filesystem::is_directory(path)) throw InputError(display_name_, 0, "is a directory, expected a file");
  if (!owned_->is_open()) {
    throw InputError(display_name_, 0, std::filesystem::exists(path) ? "cannot open for reading" : "file does not exist");
  }
  in_ = owned_.get();
}

TextLineReader::TextLineReader(std::istream& in, std::string display_name) : in_(&in), display_name_(std::move(display_name)) {}

void TextLineReader::fail(const std::string& what) const { throw InputError(display_name_, line_number_, what); }

bool TextLineReader::next_any() {
  if (!std::getline(*in_, line_)) {
    if (in_->bad()) fail("read error after this line");
    return false;
  }
  ++line_number_;
  // getline stops at end of file without a line end only when the line was cut short.
  unterminated_ = in_->eof();
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  if (line_number_ == 1 && line_.starts_with("\xEF\xBB\xBF")) line_.erase(0, 3);
  return true;
}

bool TextLineReader::next() {
  if (!next_any()) return false;
  if (!line_.empty()) return true;
  const std::int64_t empty_line = line_number_;
  while (next_any()) {
    if (!line_.empty()) {
      throw InputError(display_name_, empty_line, "empty line inside the data (only trailing empty lines are allowed)");
    }
  }
  return false;
}

void TextLineReader::split_exactly(std::span<std::string_view> cells, std::string_view kind,
                                   std::string_view layout) const {
  const std::size_t count = split_csv_cells(line_, cells);
  if (count != cells.size()) {
    fail(std::string(kind) + " has " + std::to_string(count) + " fields, expected " + std::to_string(cells.size()) +
         " (" + std::string(layout) + ")");
  }
}

std::size_t split_csv_cells(std::string_view line, std::span<std::string_view> cells) {
  std::size_t count = 0;
  for (;;) {
    const auto comma = line.find(',');
    if (count < cells.size()) cells[count] = line.substr(0, comma);
    ++count;
    if (comma == std::string_view::npos) return count;
    line.remove_prefix(comma + 1);
  }
}

std::optional<double> parse_finite_number(std::string_view cell) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string quote_cell(std::string_view text) {
  // Appended piecewise: GCC 12 at -O3 warns falsely (-Wrestrict) on "`" + std::string(...).
  const bool shortened = text.size() > kMaxQuotedCell;
  std::string out;
  out.reserve(kMaxQuotedCell + 5);
  out += '`';
  out.append(shortened ? text.substr(0, kMaxQuotedCell) : text);
  out.append(shortened ? "...`" : "`");
  return out;
}

}  // namespace handloco
