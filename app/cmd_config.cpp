// handloco config: the configuration file (print the defaults, check a file).

#include <iostream>
#include <memory>

#include "command.hpp"
#include "handloco/pipe/config.hpp"
#include "path_option.hpp"

namespace handloco::app {
namespace {

struct ConfigFlags {
  bool print_defaults = false;
  std::filesystem::path check;
};

}  // namespace

void add_config_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<ConfigFlags>();
  auto* cmd = app.add_subcommand("config",
                                 "The configuration file (handloco-config/1): print the built-in defaults as a "
                                 "complete, valid file, or check a file and print it completed with the defaults");
  auto* print = cmd->add_flag("--print-defaults", flags->print_defaults,
                              "print every parameter with its default value (a complete, valid config file)");
  auto* check = add_path_option(cmd, "--check", flags->check,
                                "read FILE, report the first error (file:line: key: what), else print it completed")
                    ->option_text("FILE");
  print->excludes(check);
  check->excludes(print);
  cmd->callback([&action, flags] {
    if (!flags->print_defaults && flags->check.empty()) {
      throw CLI::RequiredError("config: one of --print-defaults or --check FILE");
    }
    action = [flags] {
      std::cout << config_text(flags->print_defaults ? default_config() : load_config(flags->check));
      return kExitOk;
    };
  });
}

}  // namespace handloco::app
