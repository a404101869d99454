#pragma once
// Independent runs on every core: a parallel loop over indices for the reproductions and their
// like, whose results land in slots by index so that they do not depend on the number of jobs.

#include <cstddef>
#include <functional>

#include "leeway/sim/progress.hpp"

namespace leeway::study {

// The number of jobs `jobs` asks for: 0 is one per core (at least 1).
unsigned resolve_jobs(unsigned jobs);

// Calls body(i) for every i in [0, n) on min(resolve_jobs(jobs), n) threads (the calling thread
// alone when that is 1). Each body writes only its own slot of its caller's results. Once a
// body throws, no new index starts; when all have ended, the exception of the lowest index that
// threw is rethrown: the one a serial loop would have met first. `progress`, when given, hears
// the bodies done of n after each one ends (one call at a time).
void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& body,
                  const sim::Progress* progress = nullptr);

}  // namespace leeway::study
