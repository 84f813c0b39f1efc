// echo_arguments OUT EXIT ARG...: the program test_run_program starts. Writes each ARG as
// "<bytes>:<text>\n" (UTF-8, so spaces, quotes, backslashes and non-ASCII survive unambiguously)
// to OUT and exits with EXIT: what the child received is then checked byte for byte.

#include <cstdlib>
#include <fstream>
#include <string>

#include "handloco/io/utf8_path.hpp"
#include "utf8_arguments.hpp"

int main(int argc, char** argv) {
  handloco::app::Utf8Arguments utf8(argc, argv);
  if (utf8.argc() < 3) return 100;
  std::ofstream out(handloco::path_from_utf8(utf8.argv()[1]), std::ios::binary | std::ios::trunc);
  for (int i = 3; i < utf8.argc(); ++i) {
    const std::string argument = utf8.argv()[i];
    out << argument.size() << ':' << argument << '\n';
  }
  out.close();
  return out ? std::atoi(utf8.argv()[2]) : 101;
}
