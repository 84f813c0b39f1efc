#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz_entries.hpp"

namespace handloco::fuzz {

std::string_view scratch_file(Bytes data, std::string_view extension) {
  static std::string path;
  path = (std::filesystem::temp_directory_path() /
          ("handloco-fuzz-" + std::to_string(::getpid()) + std::string(extension)))
             .string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  out.close();
  // The harness failing to write is not the parser's bug, but it must not pass silently either.
  if (!out) throw std::runtime_error("fuzz harness: cannot write " + path);
  return path;
}

}  // namespace handloco::fuzz
