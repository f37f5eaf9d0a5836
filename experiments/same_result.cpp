// same_result: whether a recomputed output file says what the committed one
// says (scripts/verify, make verify).
//
//   same_result COMMITTED RECOMPUTED
//
// Exit 0 if they agree, 1 with the first difference on stdout, 2 if either
// cannot be read. A .csv file is compared as a table (comment lines, header and
// every cell) except in the columns that describe the computation rather than
// its result: the build's commit, the machine and the wall time it took. Every
// other file is compared byte for byte.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "model/io/csv_table.hpp"

using namespace granular;

namespace {

constexpr std::array kProvenanceColumns{"commit", "machine", "wall_ms"};

bool is_provenance(const std::string& column) {
  return std::find(kProvenanceColumns.begin(), kProvenanceColumns.end(), column) != kProvenanceColumns.end();
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first difference between two tables, or an empty string.
std::string table_difference(const CsvTable& a, const CsvTable& b) {
  if (a.comments() != b.comments()) return "the comment lines differ";
  if (a.header() != b.header()) return "the header differs";
  if (a.rows() != b.rows()) return std::to_string(a.rows()) + " rows against " + std::to_string(b.rows());
  for (std::size_t r = 0; r < a.rows(); ++r)
    for (const std::string& column : a.header())
      if (!is_provenance(column) && a.cell(r, column) != b.cell(r, column))
        return "row " + std::to_string(r + 1) + ", column " + column + ": " + a.cell(r, column) + " against " +
               b.cell(r, column);
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: same_result COMMITTED RECOMPUTED\n");
    return 2;
  }
  const std::string committed = argv[1], recomputed = argv[2];
  try {
    std::string difference;
    if (committed.ends_with(".csv")) difference = table_difference(CsvTable::read(committed), CsvTable::read(recomputed));
    else if (bytes(committed) != bytes(recomputed)) difference = "the contents differ";
    if (difference.empty()) return 0;
    std::printf("%s\n", difference.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "same_result: %s\n", e.what());
    return 2;
  }
}
