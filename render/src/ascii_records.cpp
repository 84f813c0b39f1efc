// Text values -> native binary record.

#include "handloco/render/ascii_records.hpp"

#include <charconv>
#include <cstring>
#include <limits>

#include "handloco/io/input_error.hpp"
#include "handloco/render/header_text.hpp"

namespace handloco::render {

namespace {

template <typename T>
void store(std::byte* dest, T value) {
  std::memcpy(dest, &value, sizeof(T));
}

template <typename Wide, typename T>
bool parse_integer(std::string_view word, std::byte* dest) {
  Wide value{};
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || ec != std::errc() || end != word.data() + word.size()) return false;
  if (value < static_cast<Wide>(std::numeric_limits<T>::min()) || value > static_cast<Wide>(std::numeric_limits<T>::max())) {
    return false;
  }
  store(dest, static_cast<T>(value));
  return true;
}

template <typename T>
bool parse_floating(std::string_view word, std::byte* dest) {
  T value{};
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  // out of range (1e999) parses as an error: take it as the infinity it is, which drops the point.
  if (ec == std::errc::result_out_of_range && end == word.data() + word.size()) {
    value = word.front() == '-' ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
  } else if (word.empty() || ec != std::errc() || end != word.data() + word.size()) {
    return false;
  }
  store(dest, value);
  return true;
}

bool all_digits(std::string_view word) {
  if (word.empty()) return false;
  for (char c : word) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

bool parse_value(std::string_view word, ScalarType type, bool packed_colour, std::byte* dest) {
  switch (type) {
    case ScalarType::Int8: return parse_integer<std::int64_t, std::int8_t>(word, dest);
    case ScalarType::UInt8: return parse_integer<std::uint64_t, std::uint8_t>(word, dest);
    case ScalarType::Int16: return parse_integer<std::int64_t, std::int16_t>(word, dest);
    case ScalarType::UInt16: return parse_integer<std::uint64_t, std::uint16_t>(word, dest);
    case ScalarType::Int32: return parse_integer<std::int64_t, std::int32_t>(word, dest);
    case ScalarType::UInt32: return parse_integer<std::uint64_t, std::uint32_t>(word, dest);
    case ScalarType::Int64: return parse_integer<std::int64_t, std::int64_t>(word, dest);
    case ScalarType::UInt64: return parse_integer<std::uint64_t, std::uint64_t>(word, dest);
    case ScalarType::Float32:
      // PCL >= 1.10 writes a float rgb field's bits as an unsigned integer (opaque
      // colours are NaN as floats); older files hold the float itself.
      if (packed_colour && all_digits(word)) return parse_integer<std::uint64_t, std::uint32_t>(word, dest);
      return parse_floating<float>(word, dest);
    case ScalarType::Float64: return parse_floating<double>(word, dest);
  }
  return false;
}

}  // namespace

AsciiRecordParser::AsciiRecordParser(std::span<const StoredField> fields, std::size_t record_size)
    : record_size_(record_size), words_(0) {
  for (const StoredField& field : fields) {
    const bool packed = (field.name == "rgb" || field.name == "rgba") && scalar_size(field.type) == 4;
    for (std::size_t k = 0; k < field.count; ++k) {
      slots_.push_back(Slot{&field, field.access.offset + k * scalar_size(field.type), packed});
    }
    words_ += field.count;
  }
}

void AsciiRecordParser::parse(std::string_view text, std::byte* record, const std::string& file, std::int64_t line) const {
  std::size_t i = 0;
  std::size_t word_index = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
    if (i >= text.size()) break;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
    const std::string_view word = text.substr(start, i - start);
    if (word_index >= slots_.size()) {
      throw InputError(file, line, "more than the " + std::to_string(words_) + " values a point has");
    }
    const Slot& slot = slots_[word_index];
    if (!parse_value(word, slot.field->type, slot.packed_colour, record + slot.offset)) {
      throw InputError(file, line, "value " + quote_word(word) + " for '" + slot.field->name + "' is not a " +
                                       std::string(scalar_name(slot.field->type)));
    }
    ++word_index;
  }
  if (word_index != slots_.size()) {
    throw InputError(file, line, std::to_string(word_index) + " values, expected " + std::to_string(words_));
  }
}

}  // namespace handloco::render
