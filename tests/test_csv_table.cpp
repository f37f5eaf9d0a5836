// The CSV reader of the drivers: comments, quoted cells, and its errors.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <optional>

#include "model/io/csv_table.hpp"
#include "support.hpp"

namespace granular {
namespace {

std::string write(const testing::TempFolder& tmp, const std::string& text) {
  const std::string path = tmp.str("t.csv");
  std::ofstream(path) << text;
  return path;
}

TEST(CsvTable, ReadsCommentsHeaderAndQuotedCells) {
  testing::TempFolder tmp;
  const CsvTable t = CsvTable::read(write(tmp, "# T = 5 sqrt(D/g)\npanel,x,machine\na,1.5,\"AMD EPYC, 2 cores\"\n\nb,-2e-3,x\n"));
  ASSERT_EQ(t.comments().size(), 1u);
  EXPECT_EQ(t.comments()[0], "# T = 5 sqrt(D/g)");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.cell(0, "machine"), "AMD EPYC, 2 cores");
  EXPECT_EQ(t.number(1, "x"), -2e-3);
  EXPECT_EQ(t.numbers("x"), (std::vector<double>{1.5, -2e-3}));
  EXPECT_TRUE(t.has("panel"));
  EXPECT_FALSE(t.has("y"));
}

TEST(CsvTable, FindsTheFirstRowWithAValue) {
  testing::TempFolder tmp;
  const CsvTable t = CsvTable::read(write(tmp, "panel,x\na,1\nb,2\nb,3\n"));
  EXPECT_EQ(t.find("panel", "a"), std::optional<std::size_t>(0));
  EXPECT_EQ(t.find("panel", "b"), std::optional<std::size_t>(1));
  EXPECT_EQ(t.find("x", "3"), std::optional<std::size_t>(2));
  EXPECT_EQ(t.find("panel", "c"), std::nullopt);
  EXPECT_EQ(t.find("panel", ""), std::nullopt);
  EXPECT_THROW((void)t.find("pane", "a"), std::runtime_error);
}

TEST(CsvTable, ErrorsNameTheFileAndTheLine) {
  testing::TempFolder tmp;
  const auto message = [&](const std::string& text, const std::function<void(const CsvTable&)>& use = {}) {
    try {
      const CsvTable t = CsvTable::read(write(tmp, text));
      if (use) use(t);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("a,b\n1,2,3\n").find("line 2 has 3 cells, the header 2"), std::string::npos);
  EXPECT_NE(message("# only a comment\n").find("no header"), std::string::npos);
  EXPECT_NE(message("a\nx1\n", [](const CsvTable& t) { (void)t.number(0, "a"); }).find("'x1' is not a number"),
            std::string::npos);
  EXPECT_NE(message("a\n1\n", [](const CsvTable& t) { (void)t.cell(0, "b"); }).find("no column 'b'"),
            std::string::npos);
  EXPECT_THROW(CsvTable::read(tmp.str("missing.csv")), std::runtime_error);
}

}  // namespace
}  // namespace granular
