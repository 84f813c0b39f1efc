#pragma once
// Helpers for the importer tests (each writes into test::output_dir()): small files
// written from text or bytes, and an importer's rows collected.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "handloco/import/import_source.hpp"
#include "handloco/io/input_error.hpp"
#include "support/test_output.hpp"

namespace handloco::test {


inline std::filesystem::path write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::vector<CaptureRow> all_rows(ImportSource& source) {
  std::vector<CaptureRow> rows;
  CaptureRow row;
  while (source.next(row)) rows.push_back(row);
  return rows;
}

// The InputError message `run` throws; fails the test if it throws none.
inline std::string input_error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

// The InputError message a Source (an ImportSource read from a stream) gives
// for `text` read as the file `name`.
template <typename Source>
std::string import_error_of(const std::string& text, const std::string& name) {
  return input_error_of([&] {
    std::istringstream in(text);
    Source source(in, name);
    all_rows(source);
  });
}

}  // namespace handloco::test
