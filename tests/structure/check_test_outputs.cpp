// check_test_outputs TESTS_JSON BINARY_DIR
// Reads `ctest --show-only=json-v1` and checks the rule of tests/TestCases.cmake:
// every path inside BINARY_DIR that a test's command line (or environment) names
// lies in that test's own folder BINARY_DIR/test-output/<test name>, in the
// folder of a test that sets up a fixture this test requires (which it reads),
// under BINARY_DIR/test-inputs (written at configure time, read-only), or is a
// built program. So no two tests can write the same path when ctest runs them
// side by side. Prints one line per violation and exits 1 if there is any.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct TestEntry {
  std::string name;
  std::vector<std::string> tokens;  // command arguments and environment values, split into paths
  std::set<std::string> fixtures_required, fixtures_setup;
};

std::vector<std::string> string_list(const json& value) {
  std::vector<std::string> out;
  if (value.is_string()) out.push_back(value.get<std::string>());
  if (value.is_array()) {
    for (const json& v : value) {
      if (v.is_string()) out.push_back(v.get<std::string>());
    }
  }
  return out;
}

// An argument may carry paths as "-DNAME=path", "NAME=path" or a '|'- or ';'-joined list.
void split_into(const std::string& argument, std::vector<std::string>& tokens) {
  std::string piece;
  std::stringstream in(argument);
  while (std::getline(in, piece, '|')) {
    std::stringstream parts(piece);
    std::string part;
    while (std::getline(parts, part, ';')) {
      const auto eq = part.find('=');
      if (eq != std::string::npos && part.find('/') > eq) part = part.substr(eq + 1);
      if (!part.empty()) tokens.push_back(part);
    }
  }
}

bool is_under(const fs::path& path, const fs::path& dir) {
  auto p = path.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++p) {
    if (p == path.end() || *p != *d) return false;
  }
  return true;
}

bool is_built_program(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  return !ec && fs::is_regular_file(status) && (status.permissions() & fs::perms::owner_exec) != fs::perms::none;
}

std::vector<TestEntry> read_tests(const std::string& json_path) {
  std::ifstream in(json_path);
  if (!in) throw std::runtime_error(json_path + ": cannot open");
  const json doc = json::parse(in);
  std::vector<TestEntry> tests;
  for (const json& t : doc.at("tests")) {
    TestEntry entry;
    entry.name = t.at("name").get<std::string>();
    const auto command = t.contains("command") ? string_list(t.at("command")) : std::vector<std::string>{};
    // The first element is the program itself (a build product or a system tool), and so
    // is ExpectRun.cmake's -DPROGRAM=.
    for (std::size_t i = 1; i < command.size(); ++i) {
      if (command[i].rfind("-DPROGRAM=", 0) != 0) split_into(command[i], entry.tokens);
    }
    if (t.contains("properties")) {
      for (const json& p : t.at("properties")) {
        const std::string name = p.at("name").get<std::string>();
        const auto values = string_list(p.at("value"));
        if (name == "FIXTURES_REQUIRED") entry.fixtures_required.insert(values.begin(), values.end());
        if (name == "FIXTURES_SETUP") entry.fixtures_setup.insert(values.begin(), values.end());
        if (name == "ENVIRONMENT") {
          for (const auto& v : values) split_into(v, entry.tokens);
        }
      }
    }
    tests.push_back(std::move(entry));
  }
  return tests;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: check_test_outputs TESTS_JSON BINARY_DIR\n";
    return 2;
  }
  try {
    const auto tests = read_tests(argv[1]);
    const fs::path binary = fs::absolute(argv[2]).lexically_normal();
    const fs::path outputs = binary / "test-output";
    const fs::path inputs = binary / "test-inputs";

    // The test a path under test-output belongs to: the longest test name that is a prefix folder.
    auto owner_of = [&](const fs::path& path) -> const TestEntry* {
      const TestEntry* owner = nullptr;
      for (const auto& t : tests) {
        if (is_under(path, outputs / t.name) && (owner == nullptr || t.name.size() > owner->name.size())) owner = &t;
      }
      return owner;
    };

    std::size_t violations = 0, checked = 0;
    for (const auto& test : tests) {
      for (const auto& token : test.tokens) {
        if (token.empty() || token.front() != '/') continue;
        const fs::path path = fs::path(token).lexically_normal();
        if (!is_under(path, binary)) continue;
        ++checked;
        if (path == binary || is_under(path, inputs)) continue;
        if (is_under(path, outputs)) {
          const TestEntry* owner = owner_of(path);
          if (owner == nullptr) {
            std::cout << test.name << ": " << path.string() << " is in test-output/ but in no test's folder\n";
            ++violations;
          } else if (owner != &test) {
            const bool reads_fixture = std::any_of(owner->fixtures_setup.begin(), owner->fixtures_setup.end(),
                                                   [&](const std::string& f) { return test.fixtures_required.count(f); });
            if (!reads_fixture) {
              std::cout << test.name << ": names " << path.string() << ", the folder of " << owner->name
                        << ", without requiring a fixture that " << owner->name << " sets up\n";
              ++violations;
            }
          }
          continue;
        }
        if (is_built_program(path)) continue;
        std::cout << test.name << ": names " << path.string() << ", outside its own folder "
                  << (outputs / test.name).string() << " (another test may write there too)\n";
        ++violations;
      }
    }
    std::cout << tests.size() << " tests, " << checked << " paths in the build tree, " << violations
              << " outside the rule\n";
    if (checked == 0 && !tests.empty()) {
      // A check that found nothing to check proves nothing: the build folder given is not the tests'.
      std::cout << "no command line names a path in " << binary.string() << ": is BINARY_DIR the tests' build folder?\n";
      return 1;
    }
    return violations == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "check_test_outputs: " << e.what() << "\n";
    return 2;
  }
}
