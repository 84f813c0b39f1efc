#pragma once
// Bad input: carries `file:line: what` up to app/, which prints it and exits 1.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace handloco {

class InputError : public std::runtime_error {
 public:
  // line 0 means "the file as a whole" and is left out of the message.
  InputError(std::string file, std::int64_t line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  std::int64_t line() const { return line_; }

 private:
  static std::string format(const std::string& file, std::int64_t line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
  }
  std::string file_;
  std::int64_t line_;
};

}  // namespace handloco
