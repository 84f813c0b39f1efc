#pragma once
// Starting another program (ffmpeg for `replay --video`) without a shell, so paths need no
// quoting for one: run_program_posix.cpp (posix_spawnp) and run_program_win32.cpp
// (CreateProcessW, arguments quoted the way the C runtime splits them), one per build.

#include <filesystem>
#include <string>
#include <vector>

namespace handloco::app {

// The named program in a folder on PATH (on Windows also with its .exe), or empty.
std::filesystem::path find_on_path(const std::string& program);

// Runs args[0] found on PATH with the arguments args (UTF-8) and waits for it; returns its
// exit status, -1 if it could not start or did not exit normally.
int run_program(const std::vector<std::string>& args);

}  // namespace handloco::app
