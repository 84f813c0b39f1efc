#pragma once
// LZF decompression (liblzf's format, which PCL's binary_compressed PCD uses),
// written here rather than borrowed from PCL so that hostile input is checked
// at every step: a back-reference before the start, a run past either buffer's
// end or a truncated stream is an error, never an out-of-bounds access.

#include <cstddef>
#include <span>
#include <string>

namespace handloco::render {

// The most a byte of LZF can expand to: a 3-byte back-reference copies up to 264 bytes.
inline constexpr std::size_t kLzfMaxExpansion = 88;

struct LzfResult {
  std::size_t written = 0;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Decompresses all of `in` into `out`; on success `written` <= out.size().
LzfResult lzf_decompress(std::span<const std::byte> in, std::span<std::byte> out);

}  // namespace handloco::render
