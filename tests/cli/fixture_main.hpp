#pragma once
// The shared entry of the CLI fixture programs: `PROGRAM DIR` writes its fixtures into DIR.

#include <cstdio>
#include <filesystem>

namespace handloco::test {

// Runs write(DIR) after making DIR; exit 2 with a usage line unless exactly one argument is given.
template <typename Write>
int fixture_main(int argc, char** argv, const char* program, Write write) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", program);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  write(dir);
  return 0;
}

}  // namespace handloco::test
