// app/run_program.hpp (how `replay --video` starts ffmpeg) on each platform's seam:
// run_program_posix.cpp or run_program_win32.cpp. A child (echo_arguments) writes back what it
// received, so the arguments are checked byte for byte, including those a Windows command line
// must quote; its exit status comes back; a program not on PATH is found missing.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "handloco/io/utf8_path.hpp"
#include "run_program.hpp"
#include "support/test_output.hpp"

namespace handloco::app {
namespace {

namespace fs = std::filesystem;

// PATH with the folder of echo_arguments in front, for this process and the children it starts.
void put_echo_first_on_path() {
  const fs::path folder = fs::path(HANDLOCO_ECHO_ARGUMENTS).parent_path();
#ifdef _WIN32
  const wchar_t* old = _wgetenv(L"PATH");
  const std::wstring value = folder.wstring() + L";" + (old != nullptr ? old : L"");
  ASSERT_EQ(_wputenv_s(L"PATH", value.c_str()), 0);
#else
  const char* old = std::getenv("PATH");
  const std::string value = folder.string() + ":" + (old != nullptr ? old : "");
  ASSERT_EQ(::setenv("PATH", value.c_str(), 1), 0);
#endif
}

std::vector<std::string> read_back(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> arguments;
  std::size_t size = 0;
  char colon = 0;
  while (in >> size && in.get(colon) && colon == ':') {
    std::string text(size, '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    arguments.push_back(text);
    in.get();  // the newline
  }
  return arguments;
}

class RunProgram : public ::testing::Test {
 protected:
  void SetUp() override { put_echo_first_on_path(); }
  fs::path dir_ = test::output_dir();
};

TEST_F(RunProgram, FindsTheProgramOnPath) {
  const fs::path found = find_on_path("echo_arguments");
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(fs::equivalent(found, fs::path(HANDLOCO_ECHO_ARGUMENTS))) << utf8_of(found);
  EXPECT_TRUE(find_on_path("no_such_program_handloco").empty());
}

TEST_F(RunProgram, TheChildGetsEveryArgumentAsGiven) {
  const std::vector<std::string> given = {
      "plain", "two words", "", "say \"hi\"", "back\\slash", "trailing backslash\\", "quote at end\"",
      "\\\\server\\share\\x y", "C:\\Program Files\\x\\", "tab\there", "'single'", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
      "ünïcødé-手 folder/frames.ffconcat"};
  const fs::path out = dir_ / "arguments.txt";
  std::vector<std::string> args = {"echo_arguments", utf8_of(out), "0"};
  args.insert(args.end(), given.begin(), given.end());
  ASSERT_EQ(run_program(args), 0);
  EXPECT_EQ(read_back(out), given);
}

TEST_F(RunProgram, TheChildsExitStatusComesBack) {
  EXPECT_EQ(run_program({"echo_arguments", utf8_of(dir_ / "seven.txt"), "7"}), 7);
  EXPECT_EQ(run_program({"echo_arguments", utf8_of(dir_ / "zero.txt"), "0", "x"}), 0);
}

TEST_F(RunProgram, AProgramNotOnPathCannotStart) {
  EXPECT_EQ(run_program({"no_such_program_handloco", "x"}), -1);
  EXPECT_EQ(run_program({}), -1);
}

}  // namespace
}  // namespace handloco::app
