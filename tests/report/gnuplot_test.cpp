#include "leeway/report/gnuplot.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"

namespace leeway {
namespace {

namespace fs = std::filesystem;

TEST(Gnuplot, WritesTheScriptBesideAPng) {
  const fs::path dir = fs::path(::testing::TempDir()) / "leeway gnuplot test's dir";  // space and quote
  fs::create_directories(dir);
  const std::string png = (dir / "f.png").string(), gp = (dir / "f.gp").string();
  fs::remove(png);
  report::run_gnuplot(gp, report::png_preamble(png, 320, 240) + "plot x with lines title 'x'\n");
  ASSERT_TRUE(fs::exists(png));
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_TRUE(fs::exists(gp));
  fs::remove_all(dir);
}

TEST(Gnuplot, AFailingScriptIsReported) {
  const std::string gp = ::testing::TempDir() + "/leeway_bad.gp";
  EXPECT_THROW(report::run_gnuplot(gp, "this is not gnuplot\n"), core::OutputError);
}

TEST(Gnuplot, QuotesSingleQuotesByDoublingThem) {
  EXPECT_EQ(report::gp_quote("it's"), "'it''s'");
}

}  // namespace
}  // namespace leeway
