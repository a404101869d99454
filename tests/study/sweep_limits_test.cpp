// Sweep ranges are counted in floating point before they become integers, and sweep.csv on a
// full disk is reported.

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"
#include "leeway/study/sweep.hpp"
#include "support/temp_dir.hpp"

namespace leeway {
namespace {

TEST(SweepLimits, ARangeBeyondAnyIntegerIsRefused) {
  for (const std::string spec : {"run.seed=0:1e20:1", "run.seed=0:1e300:1e-300", "run.seed=0:1e18:1e-300",
                                 "wind.from_deg=0:1:1e-308"})
    EXPECT_THROW(study::parse_axis(spec), core::InputError) << spec;
}

TEST(SweepLimits, TheLimitIsOneHundredThousandValues) {
  EXPECT_EQ(study::parse_axis("run.seed=1:100000:1").values.size(), 100000u);
  EXPECT_THROW(study::parse_axis("run.seed=1:100001:1"), core::InputError);
  try {
    study::parse_axis("run.seed=0:1e20:1");
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 100000 values"), std::string::npos) << e.what();
  }
}

TEST(SweepLimits, SweepCsvOnAFullDiskThrows) {
  testing::TempDir dir;
  const auto path = dir.path() / "sweep.csv";
  std::filesystem::create_symlink("/dev/full", dir.path() / (".sweep.csv." + std::to_string(::getpid()) + ".tmp"));
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.seed=1,2")};
  const auto runs = study::run_sweep("course_control", {"run.duration_s=1"}, axes, 1);
  EXPECT_THROW(study::write_sweep_csv(path.string(), axes, runs), core::OutputError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace leeway
