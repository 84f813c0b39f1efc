// What BinaryFile does the same way on every platform (the reads themselves are in
// binary_file_posix.cpp and binary_file_win32.cpp).

#include "handloco/render/binary_file.hpp"

namespace handloco::render {

std::string BinaryFile::read_head(std::size_t max_bytes) const {
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(size_, max_bytes)), '\0');
  read_at(0, std::as_writable_bytes(std::span<char>(head)));
  return head;
}

}  // namespace handloco::render
