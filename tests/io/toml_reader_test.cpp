// TomlReader: typed, range-checked reads of one TOML table; unread keys are errors; messages name
// file:line:col, the dotted key, the value and what is allowed.

#include "leeway/io/toml_reader.hpp"

#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "support/input_error.hpp"

namespace leeway::io {
namespace {

using leeway::testing::Contains;
using leeway::testing::input_error;

// Lines: 1 a, 2 b, 3 c, 4 d, 5 e, 6 f, 7 (blank), 8 [sub], 9 g
constexpr const char* kText =
    "a = 1.5\n"
    "b = 3\n"
    "c = \"x\"\n"
    "d = true\n"
    "e = nan\n"
    "f = [1, 2]\n"
    "\n"
    "[sub]\n"
    "g = 42\n";

class TomlReaderTest : public ::testing::Test {
 protected:
  toml::table table_ = toml::parse(std::string_view(kText), std::string_view("t.toml"));
  TomlReader root_{table_, ""};
};

// ---------------------------------------------------------------------------------------------
// where()

TEST(TomlWhere, FileLineColumn) {
  toml::source_region r;
  r.begin = {3, 7};
  r.path = std::make_shared<const std::string>("dir/f.toml");
  EXPECT_EQ(where(r), "dir/f.toml:3:7");
}

TEST(TomlWhere, OverrideTextIsGivenAsIs) {
  toml::source_region r;
  r.begin = {1, 5};
  r.path = std::make_shared<const std::string>("--set wind.from_deg=400");
  EXPECT_EQ(where(r), "--set wind.from_deg=400");
}

TEST(TomlWhere, ParsedNodeKnowsItsLine) {
  const toml::table t = toml::parse(std::string_view("x = 1\n\n  y = 2\n"), std::string_view("p.toml"));
  EXPECT_EQ(where(t.get("y")->source()), "p.toml:3:7");
}

// ---------------------------------------------------------------------------------------------
// number / degrees

TEST_F(TomlReaderTest, NumberInRange) {
  EXPECT_DOUBLE_EQ(root_.number("a", 0, 2, "m"), 1.5);
}

TEST_F(TomlReaderTest, IntegerIsAcceptedAsNumber) {
  EXPECT_DOUBLE_EQ(root_.number("b", 0, 10, "m"), 3.0);
}

TEST_F(TomlReaderTest, RangeEndsAreInclusive) {
  EXPECT_DOUBLE_EQ(root_.number("a", 1.5, 1.5, "m"), 1.5);
}

TEST_F(TomlReaderTest, NumberOutOfRangeNamesLineKeyValueRangeAndUnit) {
  const std::string msg = input_error([&] { root_.number("a", 0, 1, "m/s"); });
  EXPECT_TRUE(Contains(msg, "t.toml:1:"));
  EXPECT_TRUE(Contains(msg, "a = 1.5"));
  EXPECT_TRUE(Contains(msg, "[0, 1] m/s"));
}

TEST_F(TomlReaderTest, NumberBelowRangeIsRejectedToo) {
  const std::string msg = input_error([&] { root_.number("b", 4, 10, "kg"); });
  EXPECT_TRUE(Contains(msg, "t.toml:2:"));
  EXPECT_TRUE(Contains(msg, "b = 3"));
  EXPECT_TRUE(Contains(msg, "[4, 10] kg"));
}

TEST_F(TomlReaderTest, NanIsOutsideAnyRange) {
  const std::string msg = input_error([&] { root_.number("e", -1e300, 1e300, "m"); });
  EXPECT_TRUE(Contains(msg, "t.toml:5:"));
  EXPECT_TRUE(Contains(msg, "outside the allowed range"));
}

TEST_F(TomlReaderTest, StringWhereNumberExpectedNamesValueAndType) {
  const std::string msg = input_error([&] { root_.number("c", 0, 1, "m"); });
  EXPECT_TRUE(Contains(msg, "t.toml:3:"));
  EXPECT_TRUE(Contains(msg, "c = \"x\" must be a number in [0, 1] m, not a string"));
}

TEST_F(TomlReaderTest, OtherTypesWhereNumberExpected) {
  EXPECT_TRUE(Contains(input_error([&] { root_.number("d", 0, 1, "m"); }), "not a boolean"));
  EXPECT_TRUE(Contains(input_error([&] { root_.number("f", 0, 1, "m"); }), "not an array"));
  EXPECT_TRUE(Contains(input_error([&] { root_.number("sub", 0, 1, "m"); }), "not a table"));
}

TEST_F(TomlReaderTest, MissingNumberUsesFallbackOrFails) {
  EXPECT_DOUBLE_EQ(root_.number("zz", 0, 10, "m", 2.5), 2.5);
  const std::string msg = input_error([&] { root_.number("yy", 0, 10, "m"); });
  EXPECT_TRUE(Contains(msg, "yy is missing"));
  EXPECT_TRUE(Contains(msg, "[0, 10] m"));
}

TEST_F(TomlReaderTest, FallbackIsNotUsedWhenKeyPresent) {
  EXPECT_DOUBLE_EQ(root_.number("a", 0, 10, "m", 9.0), 1.5);
}

TEST_F(TomlReaderTest, DegreesAreReturnedInRadians) {
  EXPECT_DOUBLE_EQ(root_.degrees("b", -10, 10), core::deg2rad(3.0));
  EXPECT_DOUBLE_EQ(root_.degrees("nope", 0, 360, 90.0), core::kPi / 2);
  // the range is checked in degrees, and the message says deg
  const std::string msg = input_error([&] { root_.degrees("b", 0, 2); });
  EXPECT_TRUE(Contains(msg, "b = 3 is outside the allowed range [0, 2] deg"));
}

// ---------------------------------------------------------------------------------------------
// integer / boolean / string

TEST_F(TomlReaderTest, Integer) {
  EXPECT_EQ(root_.integer("b", 0, 10), 3);
  EXPECT_EQ(root_.integer("zz", 0, 10, 7), 7);
  const std::string range = input_error([&] { root_.integer("b", 5, 10); });
  EXPECT_TRUE(Contains(range, "t.toml:2:"));
  EXPECT_TRUE(Contains(range, "b = 3 is outside the allowed range [5, 10]"));
  const std::string type = input_error([&] { root_.integer("a", 0, 10); });
  EXPECT_TRUE(Contains(type, "t.toml:1:"));
  EXPECT_TRUE(Contains(type, "a = 1.5 must be an integer in [0, 10], not a number"));
  EXPECT_TRUE(Contains(input_error([&] { root_.integer("yy", 0, 10); }), "yy is missing"));
}

TEST_F(TomlReaderTest, Boolean) {
  EXPECT_TRUE(root_.boolean("d"));
  EXPECT_FALSE(root_.boolean("zz", false));
  const std::string msg = input_error([&] { root_.boolean("b"); });
  EXPECT_TRUE(Contains(msg, "t.toml:2:"));
  EXPECT_TRUE(Contains(msg, "b = 3 must be true or false, not an integer"));
  EXPECT_TRUE(Contains(input_error([&] { root_.boolean("yy"); }), "yy is missing"));
}

TEST_F(TomlReaderTest, StringAnyOrOneOfAllowed) {
  EXPECT_EQ(root_.string("c"), "x");
  EXPECT_EQ(root_.string("c", {"w", "x"}), "x");
  EXPECT_EQ(root_.string("zz", {"w", "x"}, "w"), "w");
  const std::string msg = input_error([&] { root_.string("c", {"p", "q"}); });
  EXPECT_TRUE(Contains(msg, "t.toml:3:"));
  EXPECT_TRUE(Contains(msg, "c = \"x\" is not allowed"));
  EXPECT_TRUE(Contains(msg, "\"p\", \"q\""));
  const std::string type = input_error([&] { root_.string("a"); });
  EXPECT_TRUE(Contains(type, "a = 1.5 must be a string, not a number"));
  EXPECT_TRUE(Contains(input_error([&] { root_.string("yy", {"p"}); }), "yy is missing: give one of \"p\""));
}

// ---------------------------------------------------------------------------------------------
// tables, dotted keys, unknown keys

TEST_F(TomlReaderTest, SubTableDottedNames) {
  TomlReader sub = root_.table("sub");
  EXPECT_EQ(sub.path(), "sub");
  EXPECT_EQ(sub.dotted("g"), "sub.g");
  EXPECT_EQ(root_.dotted("a"), "a");
  EXPECT_EQ(sub.integer("g", 0, 100), 42);
  const std::string msg = input_error([&] { sub.integer("g", 0, 10); });
  EXPECT_TRUE(Contains(msg, "t.toml:9:"));
  EXPECT_TRUE(Contains(msg, "sub.g = 42"));
}

TEST_F(TomlReaderTest, AbsentTableIsEmptyUnlessRequired) {
  TomlReader opt = root_.table("opt");
  EXPECT_EQ(opt.path(), "opt");
  EXPECT_FALSE(opt.has("x"));
  EXPECT_DOUBLE_EQ(opt.number("x", 0, 1, "m", 0.5), 0.5);
  EXPECT_NO_THROW(opt.reject_unknown());
  const std::string msg = input_error([&] { root_.table("req", true); });
  EXPECT_TRUE(Contains(msg, "req is missing: give a table [req]"));
  // nested names
  TomlReader nested = opt.table("deeper");
  EXPECT_EQ(nested.dotted("k"), "opt.deeper.k");
}

TEST_F(TomlReaderTest, NonTableWhereTableExpected) {
  const std::string msg = input_error([&] { root_.table("b"); });
  EXPECT_TRUE(Contains(msg, "t.toml:2:"));
  EXPECT_TRUE(Contains(msg, "b = 3 must be a table, not an integer"));
}

TEST_F(TomlReaderTest, RejectUnknownNamesFirstUnreadKeyAndListsKnownOnes) {
  root_.number("a", 0, 2, "m");
  root_.integer("b", 0, 10);
  const std::string msg = input_error([&] { root_.reject_unknown(); });
  EXPECT_TRUE(Contains(msg, "t.toml:3:"));
  EXPECT_TRUE(Contains(msg, "unknown key 'c'"));
  EXPECT_TRUE(Contains(msg, "known keys here: a, b"));
}

TEST_F(TomlReaderTest, FailedReadsCountAsReadButNodeLookupsDoNot) {
  root_.number("a", 0, 2, "m");
  root_.integer("b", 0, 10);
  root_.string("c");
  root_.boolean("d");
  EXPECT_ANY_THROW(root_.number("e", 0, 1, "m"));  // a failed read still counts as read
  root_.node("f");                                  // node() alone does not mark it read
  EXPECT_TRUE(Contains(input_error([&] { root_.reject_unknown(); }), "unknown key 'f'"));
}

TEST_F(TomlReaderTest, RejectUnknownInSubTableGivesDottedKey) {
  TomlReader sub = root_.table("sub");
  const std::string msg = input_error([&] { sub.reject_unknown(); });
  EXPECT_TRUE(Contains(msg, "t.toml:9:"));
  EXPECT_TRUE(Contains(msg, "unknown key 'sub.g'"));
}

TEST_F(TomlReaderTest, FallbackReadsCountAsKnown) {
  TomlReader sub = root_.table("sub");
  sub.integer("g", 0, 100);
  sub.number("h", 0, 1, "m", 0.0);
  EXPECT_NO_THROW(sub.reject_unknown());
}

TEST_F(TomlReaderTest, HasAndNode) {
  EXPECT_TRUE(root_.has("a"));
  EXPECT_FALSE(root_.has("zz"));
  ASSERT_NE(root_.node("c"), nullptr);
  EXPECT_TRUE(root_.node("c")->is_string());
  EXPECT_EQ(root_.node("zz"), nullptr);
  EXPECT_EQ(&root_.raw(), &table_);
}

}  // namespace
}  // namespace leeway::io
