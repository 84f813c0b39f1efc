// Shared header-line handling for the PLY and PCD readers.

#include "handloco/render/header_text.hpp"

#include <charconv>
#include <cstdio>

#include "handloco/io/input_error.hpp"

namespace handloco::render {

HeaderLines::HeaderLines(std::string_view head, std::uint64_t file_size, std::string file)
    : head_(head), file_size_(file_size), file_(std::move(file)) {}

std::optional<std::string_view> HeaderLines::next() {
  if (pos_ >= head_.size()) return std::nullopt;
  const std::size_t newline = head_.find('\n', pos_);
  if (newline == std::string_view::npos) {
    pos_ = head_.size();
    ++line_;
    return std::nullopt;  // an unterminated last line: the caller reports what it was waiting for
  }
  std::string_view line = head_.substr(pos_, newline - pos_);
  pos_ = newline + 1;
  ++line_;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  for (char c : line) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && c != '\t') fail("header line is not text (control byte " + std::to_string(byte) + ")");
  }
  return line;
}

void HeaderLines::fail(const std::string& what) const { throw InputError(file_, line_, what); }

void HeaderLines::fail_unterminated(std::string_view terminator) const {
  if (file_size_ > head_.size()) {
    throw InputError(file_, 0, "no " + std::string(terminator) + " line in the first " + std::to_string(head_.size()) +
                                   " bytes: not a valid header");
  }
  throw InputError(file_, line_, "file ends inside the header (no " + std::string(terminator) + " line)");
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<std::uint64_t> parse_count(std::string_view word) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

std::string quote_word(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (char c : text.substr(0, kMax)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

}  // namespace handloco::render
