// A program that ends with status 1 and no output its first N runs and then lists one
// test, as `--gtest_list_tests` would: what Wine now and then does to a program at start
// (cmake/windows/wine-run). Usage: silent_failure COUNTER_DIR N [args...]; the runs so far
// are counted in COUNTER_DIR/runs.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fputs("usage: silent_failure COUNTER_DIR N [args...]\n", stderr);
    return 2;
  }
  const std::string counter = std::string(argv[1]) + "/runs";
  int runs = 0;
  if (std::ifstream in(counter); in) in >> runs;
  if (std::ofstream out(counter); !(out << runs + 1)) {
    std::fprintf(stderr, "silent_failure: cannot write %s\n", counter.c_str());
    return 2;
  }
  if (runs < std::atoi(argv[2])) return 1;
  std::printf("Listed.\n  AfterRun%d\n", runs + 1);
  return 0;
}
