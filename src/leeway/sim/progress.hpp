#pragma once
// How long work (a run, a sweep, a reproduction) tells its caller how far it got, and learns that
// it should stop: one concept for all of them. The library knows nothing of signals: a caller
// (the CLI's SIGINT/SIGTERM handler, another thread, a test) sets the flag, and the work stops at
// its next chance, keeping what it finished.

#include <atomic>
#include <functional>
#include <stdexcept>

namespace leeway::sim {

struct Progress {
  // Set by the caller to ask the work to stop; read, never written, by the work. Null: never.
  const std::atomic<bool>* stop = nullptr;
  // Called as the work goes (often: the callee throttles), with how much is done of the total:
  // simulated seconds for a run, runs for a sweep or a reproduction. Sweeps call it from their
  // worker threads, one call at a time.
  std::function<void(double done, double total)> report;

  bool stop_requested() const { return stop && stop->load(std::memory_order_relaxed); }
  void tell(double done, double total) const {
    if (report) report(done, total);
  }
};

inline bool stop_requested(const Progress* p) { return p && p->stop_requested(); }

// Thrown by work that stops without writing anything partial (the reproductions).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace leeway::sim
