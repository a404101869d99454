// The paced loop's clock: when steps are due, the lag measured, and the slip of a loop that falls
// behind. The wall clock is given to the pacer, so nothing here sleeps.

#include <chrono>

#include <gtest/gtest.h>

#include "leeway/live/pacer.hpp"

namespace {

using leeway::live::Pacer;
using namespace std::chrono_literals;

TEST(Pacer, StepsAreDueAtSimulatedTimeOverSpeed) {
  const Pacer p(4.0, 10.0, 1.0);
  EXPECT_EQ(p.due(18.0) - p.due(10.0), std::chrono::duration_cast<Pacer::Clock::duration>(2s));
}

TEST(Pacer, MeasuresLagWithoutSlippingWhenItKeepsUp) {
  Pacer p(1.0, 0.0, 1.0);
  const auto t0 = p.due(0.0);
  p.arrived(0.0, t0);
  p.arrived(0.1, p.due(0.1) + 3ms);
  p.arrived(0.2, p.due(0.2) + 1ms);
  p.arrived(0.3, p.due(0.3) - 1ms);  // early counts as no lag
  EXPECT_NEAR(p.worst_s(), 0.003, 1e-9);
  EXPECT_NEAR(p.mean_s(), 0.001, 1e-9);
  EXPECT_TRUE(p.kept_up());
  p.finish(t0 + 1s);
  ASSERT_EQ(p.minutes().size(), 1u);
  EXPECT_EQ(p.minutes()[0].steps, 4);
  EXPECT_NEAR(p.minutes()[0].worst_s, 0.003, 1e-9);
}

TEST(Pacer, SlipsAndSaysSoWhenItFallsBehind) {
  Pacer p(2.0, 0.0, 0.5);
  const auto base = p.due(0.0);
  p.arrived(0.0, base);
  const std::string now = p.arrived(1.0, p.due(1.0) + 2s);  // 2 s late, more than 0.5 s
  EXPECT_NE(now.find("cannot keep up: 2.000 s behind"), std::string::npos) << now;  // said at once
  EXPECT_EQ(p.arrived(1.5, p.due(1.5) + 1s), "");  // and once a minute, not every step
  EXPECT_FALSE(p.kept_up());
  EXPECT_NEAR(p.slipped_s(), 3.0, 1e-9);
  // The time base moved by both slips: step 2.0 is due 0.25 s (0.5 s simulated at 2 x) after the
  // second late one.
  EXPECT_EQ(p.due(2.0) - (base + 750ms + 3s), 250ms);
  const std::string line = p.finish(base + 3s);
  EXPECT_NE(line.find("CANNOT KEEP UP"), std::string::npos) << line;
}

TEST(Pacer, MinutesCloseOnTheWallClock) {
  Pacer p(1.0, 0.0, 100.0);
  const auto base = p.due(0.0);
  EXPECT_EQ(p.arrived(0.0, base), "");
  // A step 61 s of wall time in (its lag is 1 s): minute 1 closes with its line.
  const std::string line = p.arrived(60.0, base + 61s);
  EXPECT_NE(line.find("lag in minute 1"), std::string::npos) << line;
  p.finish(base + 62s);
  ASSERT_EQ(p.minutes().size(), 2u);
  EXPECT_NEAR(p.minutes()[1].worst_s, 1.0, 1e-9);
}

TEST(Pacer, AsFastAsPossibleHasNoLag) {
  Pacer p(0.0, 0.0, 1.0);
  EXPECT_FALSE(p.paced());
  EXPECT_EQ(p.arrived(5.0, Pacer::Clock::now()), "");
  EXPECT_EQ(p.worst_s(), 0.0);
  EXPECT_TRUE(p.minutes().empty());
}

}  // namespace
