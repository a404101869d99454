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

namespace leeway {
namespace {

namespace fs = std::filesystem;

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return std::string(magic + 1, 3) == "PNG";
}

// Several figures by one gnuplot process, and `reset` before each: the first sets an x range
// that the second, which plots with the default range, must not inherit.
TEST(FigureBatch, DrawsEveryQueuedFigureAndResetsBetweenThem) {
  const fs::path dir = fs::path(::testing::TempDir()) / "leeway figure batch";
  fs::create_directories(dir);
  report::FigureBatch batch;
  const auto a = dir / "a.png", b = dir / "b.png";
  fs::remove(a);
  fs::remove(b);
  batch.add((dir / "a.gp").string(), report::png_preamble(a.string(), 320, 240) +
                                         "set xrange [5:6]\nplot x title 'x'\n");
  batch.add((dir / "b.gp").string(), report::png_preamble(b.string(), 320, 240) +
                                         "plot x title 'x'\n"
                                         "if (GPVAL_X_MIN != -10) { print 'xrange leaked'; exit status 3 }\n");
  EXPECT_EQ(batch.pending(), 2u);
  batch.draw();
  EXPECT_EQ(batch.pending(), 0u);
  EXPECT_TRUE(is_png(a));
  EXPECT_TRUE(is_png(b));
  batch.draw();  // nothing queued: nothing to do
  fs::remove_all(dir);
}

TEST(FigureBatch, AFailingScriptIsNamedWithItsLine) {
  const fs::path dir = fs::path(::testing::TempDir()) / "leeway figure batch fail";
  fs::create_directories(dir);
  report::FigureBatch batch;
  batch.add((dir / "good.gp").string(), report::png_preamble((dir / "good.png").string(), 320, 240) + "plot x\n");
  batch.add((dir / "bad.gp").string(), "this is not gnuplot\n");
  try {
    batch.draw();
    FAIL() << "a bad script drawn";
  } catch (const core::OutputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.gp\" line 1"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace leeway
