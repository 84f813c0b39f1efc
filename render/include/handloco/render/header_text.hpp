#pragma once
// Line-by-line access to a text header (PLY's and PCD's) held in memory, with
// the checks both need: every line must end inside the bytes read, be text
// (a NUL or other control byte means binary data where a header line should
// be), and the line number travels with it for file:line errors.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handloco::render {

// The most header the loaders read before giving up: far beyond any real
// header, small enough that a file without one costs nothing.
inline constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;

class HeaderLines {
 public:
  // `head`: the file's first bytes; `file_size`: all of it (to tell "header
  // too long" from "file ends inside the header").
  HeaderLines(std::string_view head, std::uint64_t file_size, std::string file);

  // The next line without its `\n` / `\r\n`; nullopt at the end of `head`.
  // Throws InputError for a line that is not text.
  std::optional<std::string_view> next();
  std::int64_t line_number() const { return line_; }
  // Offset of the byte after the current line's newline.
  std::size_t offset() const { return pos_; }
  const std::string& file() const { return file_; }

  // InputError at the current line, or "file ends inside the header" /
  // "no end of header in the first 1 MiB" when the lines ran out.
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_unterminated(std::string_view terminator) const;

 private:
  std::string_view head_;
  std::uint64_t file_size_;
  std::string file_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 0;
};

// Whitespace-separated words of a line (spaces and tabs).
std::vector<std::string_view> split_words(std::string_view line);

// A decimal unsigned integer (the whole word); nullopt for anything else, including overflow.
std::optional<std::uint64_t> parse_count(std::string_view word);

// `text` quoted for an error message, shortened when long and with control bytes escaped.
std::string quote_word(std::string_view text);

// The one of `values` whose name (`name_of(value)`) is `word`; nullopt when none is.
template <typename Enum, std::size_t N, typename NameOf>
std::optional<Enum> from_name(std::string_view word, const std::array<Enum, N>& values, NameOf name_of) {
  for (const Enum value : values) {
    if (name_of(value) == word) return value;
  }
  return std::nullopt;
}

}  // namespace handloco::render
