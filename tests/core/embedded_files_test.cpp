#include "leeway/core/embedded_files.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace leeway {
namespace {

// The data compiled in is byte for byte the file in the source tree.
TEST(EmbeddedFiles, HoldTheSourceTreesBytes) {
  for (const char* path : {"data/boats/wille2017.toml", "data/foils/naca0015_sheldahl_klimas.csv",
                           "scenarios/course_control.toml"}) {
    std::ifstream in(std::string(LEEWAY_SOURCE_DIR) + "/" + path, std::ios::binary);
    ASSERT_TRUE(in) << path;
    std::ostringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(core::embedded_file(path), ss.str()) << path;
  }
}

TEST(EmbeddedFiles, AnUnknownPathListsTheKnownOnes) {
  try {
    core::embedded_file("data/nope.csv");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("data/nope.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("data/boats/wille2017.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace leeway
