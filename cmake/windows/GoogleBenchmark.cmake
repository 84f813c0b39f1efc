# Google Benchmark for the Windows build's bench/ (HANDLOCO_BUILD_BENCH: the `windows-bench`
# preset): Debian has no MinGW package of it, so Debian's source package (benchmark 1.7.1-1,
# the release of the host's libbenchmark-dev; scripts/fetch-windows-sources) is built here
# with the same toolchain, as a static library. Included by bench/CMakeLists.txt.
#
# Provides benchmark::benchmark, as find_package(benchmark) does on Linux.
set(HANDLOCO_WINDOWS_SOURCES /usr/local/src/handloco-windows CACHE PATH
  "Debian source packages for the Windows build (scripts/fetch-windows-sources)")
set(handloco_benchmark_source ${HANDLOCO_WINDOWS_SOURCES}/benchmark)
if(NOT EXISTS ${handloco_benchmark_source}/CMakeLists.txt)
  message(FATAL_ERROR "${handloco_benchmark_source} is missing: the Windows benchmarks build Google Benchmark "
    "from Debian's sources (scripts/fetch-windows-sources fetches them; HANDLOCO_WINDOWS_SOURCES names another folder)")
endif()

# The library alone: no tests of its own (they want GoogleTest), nothing installed, and not
# its -Werror (that is for its own release builds, not for another compiler's warnings).
# Plain variables: its option()s take them (policy CMP0077), and they stay in this scope.
set(BENCHMARK_ENABLE_TESTING OFF)
set(BENCHMARK_ENABLE_GTEST_TESTS OFF)
set(BENCHMARK_ENABLE_INSTALL OFF)
set(BENCHMARK_INSTALL_DOCS OFF)
set(BENCHMARK_ENABLE_WERROR OFF)
set(BENCHMARK_ENABLE_LTO OFF)
# Debian's patch 0001 stops it reading a version from Git tags; without one its library
# VERSION property is empty (Debian's rules pass the version the same way).
set(GIT_VERSION 1.7.1)
# SYSTEM: its headers are outside the project's warning flags (handloco_warnings); its own
# sources build with its own flags. EXCLUDE_FROM_ALL: only what links it builds it.
add_subdirectory(${handloco_benchmark_source} ${CMAKE_BINARY_DIR}/google-benchmark EXCLUDE_FROM_ALL SYSTEM)
