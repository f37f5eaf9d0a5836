#pragma once
// A CSV file as the drivers write them: lines starting with '#' are comments
// (kept in order, so a reader can find a unit or a period stated there), the
// first other line is the header, and every further line a row with as many
// cells. A cell may be double-quoted to hold commas (no escaped quotes inside).
#include <concepts>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace granular {

class CsvTable {
 public:
  // Throws std::runtime_error naming the file and the line if it cannot be
  // opened, has no header, or a row has the wrong number of cells.
  static CsvTable read(const std::string& path);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::vector<std::string>& comments() const { return comments_; }
  [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
  [[nodiscard]] std::size_t rows() const { return rows_.size(); }
  [[nodiscard]] bool has(const std::string& column) const;
  // The cell of a row, by column name; throws std::runtime_error if there is no such column.
  [[nodiscard]] const std::string& cell(std::size_t row, const std::string& column) const;
  // The same as a number; throws std::runtime_error if it is not one.
  [[nodiscard]] double number(std::size_t row, const std::string& column) const;
  // The values of one column.
  [[nodiscard]] std::vector<double> numbers(const std::string& column) const;
  // The first row whose cell in the column is the value (a panel by its
  // letter, say), or none; throws std::runtime_error if there is no such column.
  [[nodiscard]] std::optional<std::size_t> find(const std::string& column, const std::string& value) const;

 private:
  std::string path_;
  std::vector<std::string> comments_, header_;
  std::vector<std::vector<std::string>> rows_;
  [[nodiscard]] std::size_t index(const std::string& column) const;
};

// A number with a fixed count of decimals, as the drivers write table cells.
std::string fixed(double value, int decimals);

// A number in 6 significant digits, or an empty cell for one not measured (not finite).
std::string number_or_empty(double value);

// A count and its noun, as a verdict's cells write it: "1 step", "3 steps", "0 steps".
std::string count_of(long long count, const std::string& noun);

// A row built cell by cell beside its column names, so that a header and its
// row cannot drift apart. Text with a comma is quoted.
class CsvRow {
 public:
  CsvRow& add(std::string column, double value) { return text(std::move(column), number_or_empty(value)); }
  CsvRow& add(std::string column, std::integral auto value) {
    return text(std::move(column), std::to_string(value));
  }
  CsvRow& add(std::string column, const std::string& value) { return text(std::move(column), value); }
  CsvRow& add(std::string column, const char* value) { return text(std::move(column), value); }
  [[nodiscard]] std::string header() const;
  [[nodiscard]] std::string line() const;

 private:
  CsvRow& text(std::string column, std::string cell);
  std::vector<std::string> columns_, cells_;
};

// Splits one CSV line into cells, removing the quotes of quoted cells.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace granular
