#include "leeway/study/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"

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

std::vector<SweepRun> run_sweep(const std::string& scenario,
                                const std::vector<std::string>& base_overrides,
                                const std::vector<SweepAxis>& axes, unsigned jobs,
                                const sim::Progress* progress) {
  std::vector<std::vector<std::string>> combos{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos)
      for (const auto& v : axis.values) {
        auto o = c;
        o.push_back(axis.key + "=" + v);
        next.push_back(std::move(o));
      }
    combos = std::move(next);
  }
  std::vector<SweepRun> runs;
  for (const auto& c : combos) {
    auto overrides = base_overrides;
    overrides.insert(overrides.end(), c.begin(), c.end());
    runs.push_back({c, io::load_scenario(scenario, overrides), {}, {}, {}});
  }
  // The runs see the stop flag only: the sweep reports runs, not simulated seconds.
  sim::Progress stop_only;
  if (progress) stop_only.stop = progress->stop;
  std::vector<char> finished(runs.size(), 0);  // a run ended (not interrupted)
  std::atomic<std::size_t> done{0};
  std::mutex report_mutex;
  const auto run_one = [&](SweepRun& r) {
    try {
      r.result = sim::run_scenario(r.scenario, nullptr, progress ? &stop_only : nullptr);
    } catch (const core::InputError& e) {
      // Checks only the boat can make (actuator limits, mass matrix): this run alone is bad.
      r.bad_input = e.what();
      return;
    }
    if (r.result.interrupted) return;
    r.metrics = sim::compute_metrics(r.result.recording, r.scenario.metrics_from_s);
    r.result.recording = {};  // a sweep keeps metrics, not trajectories
    r.scenario.text.clear();
  };
  // Runs are independent and deterministic from their own seeds: the threads only share the
  // index of the next run, so the results do not depend on the number of jobs.
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(runs.size(), 1)));
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(jobs);
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < jobs; ++w)
    workers.emplace_back([&, w] {
      try {
        for (std::size_t i = next++; i < runs.size() && !sim::stop_requested(progress); i = next++) {
          run_one(runs[i]);
          if (runs[i].result.interrupted) continue;
          finished[i] = 1;
          const std::size_t n = ++done;
          if (progress) {
            const std::lock_guard<std::mutex> hold(report_mutex);
            progress->tell(static_cast<double>(n), static_cast<double>(runs.size()));
          }
        }
      } catch (...) {
        errors[w] = std::current_exception();
        next = runs.size();
      }
    });
  for (auto& t : workers) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (done < runs.size()) {  // stopped: keep the runs that finished
    std::vector<SweepRun> kept;
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (finished[i]) kept.push_back(std::move(runs[i]));
    return kept;
  }
  return runs;
}

void write_sweep_csv(const std::string& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepRun>& runs) {
  io::AtomicFile file(path);
  std::ostream& out = file.stream();
  for (const auto& a : axes) out << a.key << ',';
  out << "status,failure_t_s,distance_north_m,distance_east_m,path_length_m,"
         "mean_speed_over_ground_mps,mean_speed_through_water_mps,mean_heel_leeward_deg,"
         "max_heel_deg,mean_drift_leeward_deg,mean_abs_rudder_deg,mean_true_wind_angle_deg,message\n";
  for (const auto& r : runs) {
    for (const auto& o : r.overrides) out << o.substr(o.find('=') + 1) << ',';
    const auto& m = r.metrics;
    // The message is quoted CSV: a failure's or a bad input's own words.
    std::string message = !r.bad_input.empty() ? r.bad_input : r.result.failure;
    std::string quoted = "\"";
    for (char c : message) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    quoted += '"';
    if (!r.bad_input.empty()) {
      out << "bad_input,,,,,,,,,,,," << quoted << '\n';
      continue;
    }
    fmt::print(out, "{},{},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.4f},{:.4f},{:.5f},{:.4f},{:.4f},{}\n",
               r.result.failed ? "failed" : "ok",
               r.result.failed ? fmt::format("{:.3f}", r.result.failure_time_s) : std::string(),
               m.distance_north_m, m.distance_east_m, m.path_length_m, m.mean_speed_over_ground_mps,
               m.mean_speed_through_water_mps, m.mean_heel_leeward_deg, m.max_heel_deg,
               m.mean_drift_leeward_deg, m.mean_abs_rudder_deg, m.mean_true_wind_angle_deg,
               message.empty() ? std::string() : quoted);
  }
  file.publish();  // every byte checked, the last flush and the close included
}

}  // namespace leeway::study
