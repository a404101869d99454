// Tests for leeway/core/csv_table.hpp: parse_csv and CsvTable.

#include "leeway/core/csv_table.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "support/input_error.hpp"

namespace {

using leeway::core::CsvTable;
using leeway::core::InputError;
using leeway::core::parse_csv;
using leeway::testing::input_error;

TEST(ParseCsv, CommentsHeaderAndRows) {
  const std::string text =
      "# source: a test\n"
      "#   second comment  \n"
      "x,y , z\n"
      "1, 2.5 ,-3e2\n"
      "\n"
      "# a comment between rows\n"
      "4,5,6\n";
  const CsvTable t = parse_csv(text, "t.csv");
  EXPECT_EQ(t.source, "t.csv");
  ASSERT_EQ(t.names, (std::vector<std::string>{"x", "y", "z"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("x"), (std::vector<double>{1.0, 4.0}));
  EXPECT_EQ(t.column("y"), (std::vector<double>{2.5, 5.0}));
  EXPECT_EQ(t.column("z"), (std::vector<double>{-300.0, 6.0}));
  ASSERT_EQ(t.comments.size(), 3u);
  EXPECT_EQ(t.comments[0], "source: a test");
  EXPECT_EQ(t.comments[1], "second comment");  // trimmed
  EXPECT_EQ(t.comments[2], "a comment between rows");
}

TEST(ParseCsv, CrlfAndNoFinalNewline) {
  const CsvTable t = parse_csv("a,b\r\n1,2\r\n3,4", "crlf.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("b"), (std::vector<double>{2.0, 4.0}));
}

TEST(ParseCsv, HeaderOnlyGivesEmptyColumns) {
  const CsvTable t = parse_csv("a,b\n", "h.csv");
  EXPECT_EQ(t.names.size(), 2u);
  EXPECT_EQ(t.rows(), 0u);
}

TEST(ParseCsv, BadNumberNamesSourceLineAndColumn) {
  // Line numbers count every line of the file, comments and blank lines included.
  const std::string msg = input_error(
      [] { parse_csv("# c\nalpha,cl\n0,0\n\n5,abc\n", "foils/x.csv"); });
  EXPECT_NE(msg.find("foils/x.csv:5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cl"), std::string::npos) << msg;
  EXPECT_NE(msg.find("abc"), std::string::npos) << msg;
}

TEST(ParseCsv, RejectsTrailingGarbageAndEmptyCells) {
  EXPECT_NE(input_error([] { parse_csv("a,b\n1,2x\n", "g.csv"); }).find("g.csv:2"),
            std::string::npos);
  EXPECT_NE(input_error([] { parse_csv("a,b\n1,\n", "e.csv"); }).find("e.csv:2"),
            std::string::npos);
}

TEST(ParseCsv, WrongCellCountNamesSourceAndLine) {
  const std::string few = input_error([] { parse_csv("a,b,c\n1,2\n", "few.csv"); });
  EXPECT_NE(few.find("few.csv:2"), std::string::npos) << few;
  const std::string many = input_error([] { parse_csv("a,b\n1,2,3\n", "many.csv"); });
  EXPECT_NE(many.find("many.csv:2"), std::string::npos) << many;
}

TEST(ParseCsv, NoHeaderThrows) {
  const std::string msg = input_error([] { parse_csv("# only comments\n\n", "n.csv"); });
  EXPECT_NE(msg.find("n.csv"), std::string::npos) << msg;
}

TEST(ParseCsv, TextColumnsAreSkippedAndMayHoldCommas) {
  const CsvTable t =
      parse_csv("x,note\n1,free text, with commas\n2,plain\n", "txt.csv", {"note"});
  EXPECT_EQ(t.column("x"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(t.rows(), 2u);
  // Without declaring the text column the same file is rejected.
  EXPECT_THROW(parse_csv("x,note\n1,free text\n", "txt.csv"), InputError);
}

TEST(ParseCsv, RowsCountsRowsWhenFirstColumnIsText) {
  const CsvTable t = parse_csv("name,x\nfoo,1\nbar,2\n", "names.csv", {"name"});
  EXPECT_EQ(t.column("x").size(), 2u);
  EXPECT_EQ(t.rows(), 2u);
}

TEST(CsvTable, MissingColumnNamesSourceAndColumns) {
  const CsvTable t = parse_csv("alpha,cl\n0,0\n", "m.csv");
  const std::string msg = input_error([&] { (void)t.column("cd"); });
  EXPECT_NE(msg.find("m.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("alpha, cl"), std::string::npos) << msg;
}

TEST(EmbeddedFiles, FoilTablesAreEmbeddedAndParse) {
  const CsvTable t = parse_csv(
      leeway::core::embedded_file("data/foils/naca0015_sheldahl_klimas.csv"), "naca");
  EXPECT_EQ(t.names, (std::vector<std::string>{"Re", "alpha_deg", "cl", "cd"}));
  EXPECT_EQ(t.rows(), 11u * 59u);  // 11 Reynolds blocks of 59 angles each
  EXPECT_FALSE(t.comments.empty());  // the provenance line
  EXPECT_THROW(leeway::core::embedded_file("data/foils/no_such_file.csv"), std::out_of_range);
}

}  // namespace
