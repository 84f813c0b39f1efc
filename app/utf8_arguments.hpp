#pragma once
// The command line as UTF-8, on every platform. Linux hands main() its arguments as the bytes
// typed (UTF-8). Windows hands main() the arguments in the ANSI code page, which cannot hold
// most names (a "手" in a folder name is lost); the command line is UTF-16 there, and this
// converts it. On Windows it also makes the console show UTF-8 output as such.

#include <string>
#include <vector>

namespace handloco::app {

class Utf8Arguments {
 public:
  Utf8Arguments(int argc, char** argv);
  int argc() const { return static_cast<int>(pointers_.size()) - 1; }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> arguments_;
  std::vector<char*> pointers_;  // into arguments_, then a null pointer, as main's argv
};

}  // namespace handloco::app
