// LZF: a control byte either starts a literal run (ctrl < 32: ctrl + 1 bytes
// follow) or a back-reference (length ctrl >> 5, 7 meaning "add the next
// byte", plus 2; distance ((ctrl & 31) << 8) + next byte + 1).

#include "handloco/render/lzf.hpp"

#include <cstring>

namespace handloco::render {

LzfResult lzf_decompress(std::span<const std::byte> in, std::span<std::byte> out) {
  std::size_t ip = 0;
  std::size_t op = 0;
  auto fail = [&](const std::string& what) {
    return LzfResult{op, what + " (at compressed byte " + std::to_string(ip) + ", output byte " + std::to_string(op) + ")"};
  };
  while (ip < in.size()) {
    const auto ctrl = static_cast<unsigned>(in[ip++]);
    if (ctrl < 32) {
      const std::size_t length = ctrl + 1;
      if (length > in.size() - ip) return fail("literal run past the end of the compressed data");
      if (length > out.size() - op) return fail("literal run past the declared uncompressed size");
      std::memcpy(out.data() + op, in.data() + ip, length);
      ip += length;
      op += length;
      continue;
    }
    std::size_t length = ctrl >> 5;
    if (length == 7) {
      if (ip >= in.size()) return fail("back-reference length byte missing");
      length += static_cast<unsigned>(in[ip++]);
    }
    length += 2;
    if (ip >= in.size()) return fail("back-reference distance byte missing");
    const std::size_t distance = ((ctrl & 0x1fu) << 8) + static_cast<unsigned>(in[ip++]) + 1;
    if (distance > op) return fail("back-reference before the start of the output");
    if (length > out.size() - op) return fail("back-reference past the declared uncompressed size");
    // Byte by byte: source and destination overlap when distance < length (a repeated run).
    const std::size_t from = op - distance;
    for (std::size_t k = 0; k < length; ++k) out[op + k] = out[from + k];
    op += length;
  }
  return LzfResult{op, {}};
}

}  // namespace handloco::render
