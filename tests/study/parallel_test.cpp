// The reproductions' parallel loop: every index once, results by slot, the serial loop's error.

#include "leeway/study/parallel.hpp"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace leeway {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnceAndCountsThem) {
  for (unsigned jobs : {1u, 2u, 5u, 40u}) {
    std::vector<int> visits(37, 0);
    std::vector<double> told;
    sim::Progress progress;
    progress.report = [&](double done, double total) {
      EXPECT_EQ(total, 37.0);
      told.push_back(done);
    };
    study::parallel_for(visits.size(), jobs, [&](std::size_t i) { ++visits[i]; }, &progress);
    for (int v : visits) EXPECT_EQ(v, 1) << jobs << " jobs";
    ASSERT_EQ(told.size(), 37u);
    for (std::size_t k = 0; k < told.size(); ++k) EXPECT_EQ(told[k], static_cast<double>(k + 1));  // one call at a time
  }
}

TEST(ParallelFor, UsesSeveralThreadsWhenAsked) {
  std::atomic<int> inside{0}, most{0};
  study::parallel_for(8, 2, [&](std::size_t) {
    const int now = ++inside;
    for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {}
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    --inside;
  });
  EXPECT_EQ(most.load(), 2);
}

// The error a serial loop would have met first, whatever thread met its own first.
TEST(ParallelFor, RethrowsTheLowestIndexThatThrew) {
  for (unsigned jobs : {1u, 2u, 4u}) {
    try {
      study::parallel_for(20, jobs, [&](std::size_t i) {
        if (i == 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the later error comes first
          throw std::runtime_error("three");
        }
        if (i == 4) throw std::runtime_error("four");
      });
      FAIL() << "nothing thrown";
    } catch (const std::runtime_error& e) {
      // one job never reaches 4; more may run 4 first, and 3 (already under way) still counts
      EXPECT_STREQ(e.what(), "three") << jobs << " jobs";
    }
  }
}

TEST(ParallelFor, ZeroJobsIsOnePerCoreAndZeroItemsIsNothing) {
  EXPECT_GE(study::resolve_jobs(0), 1u);
  EXPECT_EQ(study::resolve_jobs(3), 3u);
  study::parallel_for(0, 0, [](std::size_t) { FAIL(); });
}

}  // namespace
}  // namespace leeway
