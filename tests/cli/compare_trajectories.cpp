// compare_trajectories A B [TOLERANCE]: do two trajectory.csv files (handloco replay or xr)
// say the same thing? Text cells (hand, gesture, mode) must be equal; numeric cells (the view
// pose, probabilities, target) may differ by TOLERANCE (default 1e-6), because builds for
// other platforms link other maths libraries. Prints the largest difference per column; exit 0
// when they agree, 1 when they do not, 2 when a file cannot be read.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool read_rows(const char* path, std::vector<std::vector<std::string>>& rows) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    rows.push_back(cells_of(line));
  }
  return !rows.empty();
}

bool number(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: compare_trajectories A.csv B.csv [TOLERANCE]\n");
    return 2;
  }
  const double tolerance = argc == 4 ? std::strtod(argv[3], nullptr) : 1e-6;
  std::vector<std::vector<std::string>> a;
  std::vector<std::vector<std::string>> b;
  for (auto [path, rows] : {std::pair{argv[1], &a}, std::pair{argv[2], &b}}) {
    if (!read_rows(path, *rows)) {
      std::fprintf(stderr, "%s: cannot read it, or it is empty\n", path);
      return 2;
    }
  }
  const auto& header = a.front();
  if (header != b.front()) {
    std::printf("the headers differ\n");
    return 1;
  }
  if (a.size() != b.size()) {
    std::printf("%zu rows against %zu\n", a.size() - 1, b.size() - 1);
    return 1;
  }
  std::vector<double> largest(header.size(), 0.0);
  long mismatches = 0;
  for (std::size_t row = 1; row < a.size(); ++row) {
    if (a[row].size() != header.size() || b[row].size() != header.size()) {
      std::printf("row %zu: %zu and %zu cells, the header has %zu\n", row, a[row].size(), b[row].size(), header.size());
      return 1;
    }
    for (std::size_t column = 0; column < header.size(); ++column) {
      const std::string& x = a[row][column];
      const std::string& y = b[row][column];
      if (x == y) continue;
      double u = 0.0;
      double v = 0.0;
      const bool numeric = number(x, u) && number(y, v);
      const double difference = numeric ? std::abs(u - v) : INFINITY;
      if (numeric) largest[column] = std::max(largest[column], difference);
      if (difference > tolerance && mismatches++ < 10) {
        std::printf("row %zu, %s: %s against %s\n", row, header[column].c_str(), x.c_str(), y.c_str());
      }
    }
  }
  std::printf("%zu rows, %zu columns; largest differences:", a.size() - 1, header.size());
  for (std::size_t column = 0; column < header.size(); ++column) {
    if (largest[column] > 0.0) std::printf(" %s %.3g", header[column].c_str(), largest[column]);
  }
  std::printf("%s\n", mismatches == 0 ? " (every other cell equal)" : "");
  if (mismatches > 0) {
    std::printf("%ld cells differ by more than %g or in text\n", mismatches, tolerance);
    return 1;
  }
  std::printf("the same within %g\n", tolerance);
  return 0;
}
