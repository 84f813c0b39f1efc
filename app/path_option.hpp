#pragma once
// Path options read as UTF-8 on every platform. CLI11 fills a std::filesystem::path by
// assigning it the argument's std::string, which Windows does not read as UTF-8
// (handloco/io/utf8_path.hpp); these options convert through Utf8PathArgument instead.
// The arguments themselves are UTF-8 (utf8_arguments.hpp).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "handloco/io/utf8_path.hpp"

namespace handloco::app {

// What CLI11 converts a path argument to before it assigns the option's path.
struct Utf8PathArgument {
  std::filesystem::path path;
  Utf8PathArgument& operator=(const std::string& utf8) {
    path = path_from_utf8(utf8);
    return *this;
  }
  operator std::filesystem::path() const { return path; }  // NOLINT: CLI11 assigns through it
};

inline CLI::Option* add_path_option(CLI::App* cmd, std::string name, std::filesystem::path& target,
                                    std::string description) {
  return cmd->add_option<std::filesystem::path, Utf8PathArgument>(std::move(name), target, std::move(description));
}
inline CLI::Option* add_path_option(CLI::App* cmd, std::string name, std::vector<std::filesystem::path>& target,
                                    std::string description) {
  return cmd->add_option<std::vector<std::filesystem::path>, std::vector<Utf8PathArgument>>(
      std::move(name), target, std::move(description));
}
inline CLI::Option* add_path_option(CLI::App* cmd, std::string name, std::optional<std::filesystem::path>& target,
                                    std::string description) {
  return cmd->add_option<std::optional<std::filesystem::path>, Utf8PathArgument>(std::move(name), target,
                                                                                std::move(description));
}

}  // namespace handloco::app
