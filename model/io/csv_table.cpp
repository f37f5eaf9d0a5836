#include "model/io/csv_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace granular {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) cells.emplace_back();
    else if (c != '\r') cells.back() += c;
  }
  return cells;
}

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be opened");
  CsvTable t;
  t.path_ = path;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.comments_.push_back(line);
      continue;
    }
    std::vector<std::string> cells = split_csv_line(line);
    if (t.header_.empty()) {
      t.header_ = std::move(cells);
      continue;
    }
    if (cells.size() != t.header_.size())
      throw std::runtime_error(path + ": line " + std::to_string(number) + " has " + std::to_string(cells.size()) +
                               " cells, the header " + std::to_string(t.header_.size()));
    t.rows_.push_back(std::move(cells));
  }
  if (t.header_.empty()) throw std::runtime_error(path + ": no header line");
  return t;
}

std::size_t CsvTable::index(const std::string& column) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return i;
  throw std::runtime_error(path_ + ": no column '" + column + "'");
}

bool CsvTable::has(const std::string& column) const {
  for (const std::string& h : header_)
    if (h == column) return true;
  return false;
}

const std::string& CsvTable::cell(std::size_t row, const std::string& column) const {
  return rows_.at(row)[index(column)];
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  const std::string& text = cell(row, column);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw std::runtime_error(path_ + ": row " + std::to_string(row + 1) + ", column '" + column + "': '" + text +
                             "' is not a number");
  return v;
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  std::vector<double> out;
  out.reserve(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) out.push_back(number(r, column));
  return out;
}

std::optional<std::size_t> CsvTable::find(const std::string& column, const std::string& value) const {
  const std::size_t c = index(column);
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r][c] == value) return r;
  return std::nullopt;
}

std::string number_or_empty(double value) {
  std::ostringstream o;
  o.precision(6);
  if (std::isfinite(value)) o << value;
  return o.str();
}

std::string count_of(long long count, const std::string& noun) {
  return std::to_string(count) + ' ' + noun + (count == 1 ? "" : "s");
}

CsvRow& CsvRow::text(std::string column, std::string cell) {
  columns_.push_back(std::move(column));
  cells_.push_back(cell.find(',') != std::string::npos ? '"' + cell + '"' : std::move(cell));
  return *this;
}

std::string CsvRow::header() const {
  std::string out;
  for (std::size_t k = 0; k < columns_.size(); ++k) out += (k ? "," : "") + columns_[k];
  return out;
}

std::string CsvRow::line() const {
  std::string out;
  for (std::size_t k = 0; k < cells_.size(); ++k) out += (k ? "," : "") + cells_[k];
  return out;
}

}  // namespace granular
