#include "leeway/study/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/study/parallel.hpp"

namespace leeway::study {

namespace {

double parse_number(const std::string& s, const std::string& text) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v))
    throw core::InputError(fmt::format("--vary {}: '{}' is not a number", text, s));
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = s.find(sep, start);
    parts.push_back(s.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

SweepAxis parse_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw core::InputError(fmt::format("--vary {}: expected key=v1,v2,... or key=start:stop:step", text));
  SweepAxis axis{text.substr(0, eq), {}};
  const std::string spec = text.substr(eq + 1);
  const auto range = split(spec, ':');
  if (range.size() == 3) {
    const double a = parse_number(range[0], text), b = parse_number(range[1], text),
                 step = parse_number(range[2], text);
    if (!(step > 0.0) || b < a)
      throw core::InputError(fmt::format("--vary {}: needs start <= stop and step > 0", text));
    // The count is checked in floating point, before it becomes an integer: (stop - start) / step
    // may be far beyond any integer (1e20, or inf for 0:1e300:1e-300).
    const double last = std::floor((b - a) / step + 1e-9);  // never past stop
    if (!(last < kMaxAxisValues))
      throw core::InputError(fmt::format("--vary {}: more than {} values", text, kMaxAxisValues));
    const long n = static_cast<long>(last);
    for (long i = 0; i <= n; ++i) axis.values.push_back(fmt::format("{:.10g}", a + static_cast<double>(i) * step));
  } else if (range.size() == 1) {
    axis.values = split(spec, ',');
    for (const auto& v : axis.values)
      if (v.empty()) throw core::InputError(fmt::format("--vary {}: empty value", text));
  } else {
    throw core::InputError(fmt::format("--vary {}: a range is start:stop:step", text));
  }
  return axis;
}

std::size_t sweep_combinations(const std::vector<SweepAxis>& axes) {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::string> sweep_overrides(const std::vector<SweepAxis>& axes, std::size_t index) {
  std::vector<std::string> o(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    const auto& values = axes[k].values;
    o[k] = axes[k].key + "=" + values[index % values.size()];
    index /= values.size();
  }
  return o;
}

namespace {

// The scenario text read once; each combination parses it with its overrides (what
// io::load_scenario does after reading the file, without reading it again).
struct BaseScenario {
  std::string text, source, name;
  std::vector<std::string> overrides;

  sim::Scenario load(const std::vector<std::string>& combination) const {
    sim::Scenario sc = io::parse_scenario(text, source, overrides, combination);
    sc.name = name;
    return sc;
  }
};

// The run of one combination. The runs see the stop flag only: the sweep reports runs, not
// simulated seconds.
SweepRun run_combination(const BaseScenario& base, const std::vector<SweepAxis>& axes, std::size_t index,
                         const sim::Progress* stop_only) {
  SweepRun r;
  r.index = index;
  r.overrides = sweep_overrides(axes, index);
  try {
    const sim::Scenario sc = base.load(r.overrides);
    r.seed = sc.seed;
    r.result = sim::run_scenario(sc, nullptr, stop_only);
    if (r.result.interrupted) return r;
    r.metrics = sim::compute_metrics(r.result.recording, sc.metrics_from_s);
  } catch (const core::InputError& e) {
    // Checks only the boat can make (actuator limits, mass matrix): this run alone is bad.
    r.bad_input = e.what();
  }
  r.result.recording = {};  // a sweep keeps metrics, not trajectories
  return r;
}

}  // namespace

SweepOutcome stream_sweep(const std::string& scenario, const std::vector<std::string>& base_overrides,
                          const std::vector<SweepAxis>& axes, const SweepOptions& options,
                          const std::function<void(SweepRun&&)>& sink) {
  if (options.shards == 0 || options.shard >= options.shards)
    throw core::InputError(fmt::format("--shard {}/{}: needs 0 <= K < N", options.shard, options.shards));
  const sim::Progress* progress = options.progress;
  BaseScenario base;
  {
    const sim::Scenario sc = io::load_scenario(scenario, base_overrides);
    base = {sc.text, sc.source, sc.name, base_overrides};
  }
  SweepOutcome out;
  out.combinations = sweep_combinations(axes);
  // This shard's combinations: index = shard + k * shards.
  const std::size_t first = options.shard, step = options.shards;
  out.selected = out.combinations > first ? (out.combinations - first - 1) / step + 1 : 0;
  const auto index_of = [&](std::size_t k) { return first + k * step; };
  const unsigned jobs =
      static_cast<unsigned>(std::min<std::size_t>(resolve_jobs(options.jobs), std::max<std::size_t>(out.selected, 1)));

  // Every combination of this shard loaded before the first run and dropped at once: a value the
  // loader rejects fails the sweep now, before hours of runs, and memory stays flat (a load
  // costs under 1 % of a 200 s run). Stopped meanwhile, the rest is skipped: no run will start.
  parallel_for(out.selected, jobs, [&](std::size_t k) {
    if (!sim::stop_requested(progress)) (void)base.load(sweep_overrides(axes, index_of(k)));
  });

  sim::Progress stop_only;
  if (progress) stop_only.stop = progress->stop;
  const std::size_t window = 2 * static_cast<std::size_t>(jobs);  // finished runs held at most
  std::mutex mutex;  // guards everything below, and the sink and progress calls
  std::condition_variable slot_free;
  std::size_t next = 0, written = 0, done = 0;
  std::map<std::size_t, SweepRun> held;  // finished, waiting for an earlier run (by k)
  std::exception_ptr error;
  const auto hand_over = [&](SweepRun&& r) {
    if (!r.bad_input.empty()) {
      if (out.bad_input++ == 0) {
        out.first_bad_overrides = r.overrides;
        out.first_bad_message = r.bad_input;
      }
    } else if (r.result.failed) {
      ++out.failed;
    }
    ++out.finished;
    sink(std::move(r));
  };
  // Hands over the held runs that come next in grid order.
  const auto flush = [&] {
    for (auto it = held.find(written); it != held.end(); it = held.find(written)) {
      SweepRun r = std::move(it->second);
      held.erase(it);
      ++written;
      hand_over(std::move(r));
    }
  };
  const auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      // A stop flag set while every worker waits for a slot is seen within 0.1 s.
      while (!(error || next >= out.selected || next < written + window || sim::stop_requested(progress)))
        slot_free.wait_for(lock, std::chrono::milliseconds(100));
      if (error || next >= out.selected || sim::stop_requested(progress)) return;
      const std::size_t k = next++;
      lock.unlock();
      SweepRun r;
      std::exception_ptr failure;
      try {
        r = run_combination(base, axes, index_of(k), progress ? &stop_only : nullptr);
      } catch (...) {
        failure = std::current_exception();
      }
      lock.lock();
      if (failure) {
        if (!error) error = failure;
      } else if (!r.result.interrupted) {  // a run cut short is a gap: omitted
        held.emplace(k, std::move(r));
        try {
          flush();
        } catch (...) {
          if (!error) error = std::current_exception();
        }
        ++done;
        if (progress) progress->tell(static_cast<double>(done), static_cast<double>(out.selected));
      }
      slot_free.notify_all();
    }
  };
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (unsigned w = 0; w < jobs; ++w) workers.emplace_back(work);
    for (auto& t : workers) t.join();
  }
  if (error) std::rethrow_exception(error);
  // Stopped: the runs that finished after one cut short, in their order.
  for (auto& [k, r] : held) hand_over(std::move(r));
  held.clear();
  out.interrupted = out.finished < out.selected;
  return out;
}

std::vector<SweepRun> run_sweep(const std::string& scenario,
                                const std::vector<std::string>& base_overrides,
                                const std::vector<SweepAxis>& axes, unsigned jobs,
                                const sim::Progress* progress) {
  std::vector<SweepRun> runs;
  SweepOptions options;
  options.jobs = jobs;
  options.progress = progress;
  stream_sweep(scenario, base_overrides, axes, options, [&](SweepRun&& r) { runs.push_back(std::move(r)); });
  return runs;
}

std::string sweep_csv_header(const std::vector<SweepAxis>& axes) {
  std::string h;
  for (const auto& a : axes) h += a.key + ',';
  return h +
         "status,failure_t_s,distance_north_m,distance_east_m,path_length_m,"
         "mean_speed_over_ground_mps,mean_speed_through_water_mps,mean_heel_leeward_deg,"
         "max_heel_deg,mean_drift_leeward_deg,mean_abs_rudder_deg,mean_true_wind_angle_deg,message\n";
}

SweepCsvWriter::SweepCsvWriter(const std::string& path, const std::vector<SweepAxis>& axes) : file_(path) {
  file_.stream() << sweep_csv_header(axes);
}

void SweepCsvWriter::write(const SweepRun& r) {
  std::ostream& out = file_.stream();
  for (const auto& o : r.overrides) out << o.substr(o.find('=') + 1) << ',';
  const auto& m = r.metrics;
  // The message is quoted CSV: a failure's or a bad input's own words.
  const std::string& message = !r.bad_input.empty() ? r.bad_input : r.result.failure;
  std::string quoted = "\"";
  for (char c : message) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  quoted += '"';
  if (!r.bad_input.empty()) {
    out << "bad_input,,,,,,,,,,,," << quoted << '\n';
    return;
  }
  fmt::print(out, "{},{},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.4f},{:.4f},{:.5f},{:.4f},{:.4f},{}\n",
             r.result.failed ? "failed" : "ok",
             r.result.failed ? fmt::format("{:.3f}", r.result.failure_time_s) : std::string(),
             m.distance_north_m, m.distance_east_m, m.path_length_m, m.mean_speed_over_ground_mps,
             m.mean_speed_through_water_mps, m.mean_heel_leeward_deg, m.max_heel_deg,
             m.mean_drift_leeward_deg, m.mean_abs_rudder_deg, m.mean_true_wind_angle_deg,
             message.empty() ? std::string() : quoted);
}

void SweepCsvWriter::publish() { file_.publish(); }  // every byte checked, the last flush and the close included

void write_sweep_csv(const std::string& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepRun>& runs) {
  SweepCsvWriter writer(path, axes);
  for (const auto& r : runs) writer.write(r);
  writer.publish();
}

SweepOutcome sweep_to_csv(const std::string& path, const std::string& scenario,
                          const std::vector<std::string>& base_overrides, const std::vector<SweepAxis>& axes,
                          const SweepOptions& options) {
  SweepCsvWriter writer(path, axes);
  const SweepOutcome out =
      stream_sweep(scenario, base_overrides, axes, options, [&](SweepRun&& r) { writer.write(r); });
  writer.publish();
  return out;
}

}  // namespace leeway::study
