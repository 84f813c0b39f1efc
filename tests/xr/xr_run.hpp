#pragma once
// Runs a program with extra environment variables (and some removed), its
// stdout and stderr captured: how the XR tests drive the real `handloco` binary
// through the real OpenXR loader.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace handloco::xr_test {

struct RunResult {
  int exit_code = -1;  // -1: did not exit normally (signal)
  std::string out;     // stdout
  std::string err;     // stderr
};

// `env`: name -> value (nullopt: unset it in the child).
RunResult run(const std::vector<std::string>& argv, const std::map<std::string, std::optional<std::string>>& env,
              const std::string& scratch_dir);

}  // namespace handloco::xr_test
