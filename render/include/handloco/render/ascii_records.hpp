#pragma once
// ASCII PLY and PCD bodies: each line's words are parsed into a native binary
// record of the declared layout, so ASCII files reuse the binary decoder.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/render/cloud_fields.hpp"

namespace handloco::render {

class AsciiRecordParser {
 public:
  // `fields` in line order, with their record offsets (access.offset) already
  // set; a field with count n takes n words.
  AsciiRecordParser(std::span<const StoredField> fields, std::size_t record_size);

  std::size_t record_size() const { return record_size_; }
  std::size_t words_per_line() const { return words_; }

  // Parses one line into `record` (record_size() bytes). Throws
  // InputError(file, line, what) for a wrong number of words or a word that is
  // not a value of its field's type (integers in range; floats, nan and inf).
  void parse(std::string_view text, std::byte* record, const std::string& file, std::int64_t line) const;

 private:
  struct Slot {
    const StoredField* field;
    std::size_t offset;  // in the record
    bool packed_colour;  // PCL's rgb/rgba: a float field may hold the colour word as an integer
  };
  std::vector<Slot> slots_;
  std::size_t record_size_;
  std::size_t words_;
};

}  // namespace handloco::render
