#include "leeway/study/polar.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/sim/rk4.hpp"

namespace leeway::study {

namespace {

namespace w4 = boat::wille4dof;
constexpr double kMpsPerKnot = 1852.0 / 3600.0;

// Means over one settling window.
struct WindowMeans {
  double u = 0, v = 0, phi = 0, sigma = 0, heading_error = 0, aws = 0, awa_x = 0, awa_y = 0;
  double ground_x = 0, ground_y = 0;  // ground velocity in n (m/s)
};

// The boat sailing at one true wind: the state carried from one trim to the next.
class PointSailor {
 public:
  PointSailor(const w4::Model& m, double tws_mps, double twa_rad, double dt_s, const PolarSettings& s)
      : m_(m), s_(s), dt_(dt_s), twa_(twa_rad),
        env_(env::NorsokWindParams{tws_mps, twa_rad, false, 1000, 0.4, 0.0, core::deg2rad(5.0)},
             env::CurrentParams{}, 1.0, w4::wind_heights(m), 1) {
    steps_per_control_ = std::max(1, static_cast<int>(std::lround(s.control_dt_s / dt_)));
    steps_per_window_ = std::max(1, static_cast<int>(std::lround(s.window_s / (dt_ * steps_per_control_))));
    reset();
  }

  // Sails with the boom at `boom_rad` until the speed settles (or max_evaluation_s). Returns
  // false, with `failure` set, when the run failed (capsize, beyond the model's range, NaN); the
  // state then starts again from rest for the next trim.
  bool sail(double boom_rad, WindowMeans& out, bool& settled, std::string& failure) {
    control::PdHeadingParams pd;
    pd.heading_rad = 0.0;
    pd.kp = s_.kp;
    pd.kd_s = s_.kd_s;
    pd.sail_rad = boom_rad;
    const control::PdHeading autopilot(pd);
    double previous_u = std::numeric_limits<double>::quiet_NaN();
    const int max_windows = std::max(2, static_cast<int>(s_.max_evaluation_s / s_.window_s));
    settled = false;
    for (int w = 0; w < max_windows; ++w) {
      WindowMeans sum;
      for (int c = 0; c < steps_per_window_; ++c) {
        const env::EnvSample e = env_.sample(0.0, w4::wind_height(m_, x_));
        const boat::Observation o = w4::observe(m_, t_, x_, cmd_, e);
        cmd_ = autopilot.update(o, s_.control_dt_s);
        // The boom stays to port, leeward of the true wind from starboard: the autopilot would
        // put it on the side of the apparent wind, which at a dead run flips with every yaw
        // and swings the boom across, and eq 26's boom rate then drives the boat (pumping).
        cmd_.sail_rad = boom_rad;
        for (int k = 0; k < steps_per_control_; ++k) {
          // Steady wind: the environment is sampled at t = 0 whatever the time.
          x_ = sim::rk4_step([&](double t, const w4::State& x) { return w4::deriv(m_, x, cmd_, env_, 0.0 * t); }, t_, x_, dt_);
          t_ += dt_;
        }
        simulated_ += dt_ * steps_per_control_;
        if (std::string why = w4::check(m_, x_); !why.empty() || !std::isfinite(x_.u + x_.v + x_.phi + x_.psi)) {
          failure = why.empty() ? "the state is not finite" : why;
          if (const auto* rr = m_.residuary(); rr && std::isfinite(x_.u) && !rr->in_range(x_.u)) left_table_ = true;
          reset();
          return false;
        }
        sum.u += x_.u;
        sum.v += x_.v;
        sum.phi += x_.phi;
        sum.sigma += x_.sigma;
        sum.heading_error += core::wrap_pi(x_.psi);
        sum.aws += o.apparent_wind_speed_mps;
        // The apparent wind as a vector (its angle wraps at a dead run).
        sum.awa_x += o.apparent_wind_speed_mps * std::cos(o.apparent_wind_angle_rad);
        sum.awa_y += o.apparent_wind_speed_mps * std::sin(o.apparent_wind_angle_rad);
        const core::Vec2 g = core::J_2D(x_.psi, x_.phi) * core::Vec2{x_.u, x_.v};
        sum.ground_x += g.x();
        sum.ground_y += g.y();
      }
      const double n = steps_per_window_;
      out = {sum.u / n, sum.v / n, sum.phi / n, sum.sigma / n, sum.heading_error / n, sum.aws / n, sum.awa_x / n, sum.awa_y / n,
             sum.ground_x / n, sum.ground_y / n};
      if (w >= 1 && std::abs(out.u - previous_u) < s_.settled_mps) {
        settled = true;
        break;
      }
      previous_u = out.u;
    }
    return true;
  }

  double simulated_s() const { return simulated_; }
  // Whether a trim drove the boat past the residuary-resistance table's last Froude number.
  bool left_table() const { return left_table_; }

  // The sailing state, to come back to: the search tries each refinement from the fastest state
  // found so far, so that it stays on that branch (a boat sheeted in from low speed can settle
  // stalled or rounded up, a different steady state of the same trim).
  struct Snapshot {
    w4::State x;
    boat::Command cmd;
    double t;
  };
  Snapshot snapshot() const { return {x_, cmd_, t_}; }
  void restore(const Snapshot& s) { x_ = s.x, cmd_ = s.cmd, t_ = s.t; }

  // From rest again: after a failed trim, or one whose heading was lost, so that the next trim
  // does not start turned round or capsized.
  void reset(double surge_mps = 2.0) {
    boat::InitialConditions ic;
    ic.surge_mps = surge_mps;
    x_ = w4::initial_state(m_, ic, core::Vec2{0, 0});
    cmd_ = {};
    t_ = 0.0;
  }

  const w4::Model& m_;
  const PolarSettings& s_;
  double dt_, twa_;
  env::Environment env_;
  int steps_per_control_ = 1, steps_per_window_ = 1;
  w4::State x_{};
  boat::Command cmd_{};
  double t_ = 0.0, simulated_ = 0.0;
  bool left_table_ = false;
};

}  // namespace

PolarPoint polar_point(const sim::Scenario& sc, double tws_kn, double twa_deg, const PolarSettings& s) {
  const auto* params = sc.boat.get_if<w4::Params>();
  if (!params)
    throw core::InputError(fmt::format("polar: {} sails boat.model = \"{}\"; the polar needs the 4-DOF "
                                       "boat (wille4dof), whose roll and heel it reports", sc.source, sc.boat.kind));
  const w4::Model m(*params);
  PolarPoint pt;
  pt.tws_kn = tws_kn;
  pt.twa_deg = twa_deg;
  const double twa = core::deg2rad(twa_deg);
  PointSailor boat(m, tws_kn * kMpsPerKnot, twa, std::min(sc.run.dt_s, 0.02), s);

  // Trim `deg` tried, its figures kept when it is the fastest so far.
  double best_u = -std::numeric_limits<double>::infinity(), best_deg = 0.0;
  WindowMeans best{};
  bool best_settled = false;
  std::optional<PointSailor::Snapshot> best_state, start_from;
  std::string last_failure;
  const double boom_max_deg = std::min(s.boom_max_deg, core::rad2deg(m.params().lambda_sat));
  const auto speed_at = [&](double deg) {
    WindowMeans wm;
    bool settled = false;
    std::string failure;
    ++pt.evaluations;
    if (start_from) boat.restore(*start_from);
    if (!boat.sail(core::deg2rad(deg), wm, settled, failure)) {
      last_failure = failure;
      return -std::numeric_limits<double>::infinity();
    }
    // A trim whose heading the autopilot cannot hold is not a point of this polar.
    const bool held = std::abs(core::rad2deg(wm.heading_error)) <= s.held_deg;
    const double u = held ? wm.u : -std::numeric_limits<double>::infinity();
    if (!held) {
      last_failure = fmt::format("the autopilot could not hold the heading (mean error {:.1f} deg)",
                                 core::rad2deg(wm.heading_error));
      boat.reset();
    }
    if (u > best_u) {
      best_u = u;
      best_deg = deg;
      best = wm;
      best_settled = settled;
      best_state = boat.snapshot();
    }
    return u;
  };

  // Two coarse scans, each trim starting where the previous one left the boat: from sheeted in
  // to eased, starting at fast_start_mps (a sailor builds speed before trimming in; sheeted in
  // from low speed, a balanced boat in a breeze may round up or stall before the rudder bites:
  // 16 kn at 40 deg made 2.9 m/s from 4 m/s, 0.4 m/s from 2), and from eased to sheeted in from
  // 2 m/s (from eased it may stay on a slow branch). Then a golden-section search around the
  // best, each trim tried from the fastest state found.
  double scan_best = 0.0, scan_u = -std::numeric_limits<double>::infinity();
  const int scan_n = static_cast<int>(std::floor(boom_max_deg / s.scan_step_deg + 1e-9));
  for (const bool easing : {true, false}) {
    boat.reset(easing ? s.fast_start_mps : 2.0);
    for (int i = 0; i <= scan_n; ++i) {
      const double deg = (easing ? i : scan_n - i) * s.scan_step_deg;
      const double u = speed_at(deg);
      if (u > scan_u) scan_u = u, scan_best = deg;
    }
  }
  if (std::isfinite(scan_u)) {
    start_from = best_state;
    double a = std::max(0.0, scan_best - s.scan_step_deg), b = std::min(boom_max_deg, scan_best + s.scan_step_deg);
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - r * (b - a), d = a + r * (b - a);
    double fc = speed_at(c), fd = speed_at(d);
    while (b - a > s.trim_tolerance_deg) {
      if (fc >= fd) {
        b = d, d = c, fd = fc;
        c = b - r * (b - a), fc = speed_at(c);
      } else {
        a = c, c = d, fc = fd;
        d = a + r * (b - a), fd = speed_at(d);
      }
    }
    // The best trim once more, from the state the search left: its figures are the point's.
    speed_at(best_deg);
  }
  pt.simulated_s = boat.simulated_s();
  if (!std::isfinite(best_u)) {
    pt.note = last_failure.empty() ? "no trim sailed" : last_failure;
    return pt;
  }
  // Wind from starboard: the boat heels to port (phi < 0), drifts to port (v < 0); + rudder
  // turns it to port, away from the wind, which is what weather helm asks for.
  pt.ok = best_settled;
  if (!best_settled) pt.note = fmt::format("speed not settled within {:g} s", s.max_evaluation_s);
  // Moving more sideways than ahead (leeway beyond 45 deg: the keel stalled, the boat pushed
  // bodily to leeward) is drifting, not a point of sail a routing program should plan with.
  const double leeway_deg = -core::rad2deg(std::atan2(best.v, best.u));
  if (pt.ok && !(std::abs(leeway_deg) <= 45.0)) {
    pt.ok = false;
    pt.note = fmt::format("drifting, not sailing: leeway {:.0f} deg at {:.2f} kn", leeway_deg, best.u / kMpsPerKnot);
  }
  // Some trim went faster than the resistance table reaches: the fastest trim left inside it is
  // a trim held back to stay there, not the boat's speed, which the table cannot give.
  if (boat.left_table()) {
    pt.ok = false;
    pt.note = fmt::format("a trim took the boat past the residuary-resistance table (Fn > {:g}): its speed there "
                          "is unknown (the fastest trim inside the table made {:.2f} kn)",
                          m.residuary()->max_froude(), best.u / kMpsPerKnot);
  }
  pt.speed_mps = best.u;
  pt.vmg_mps = best.ground_x * std::cos(twa) + best.ground_y * std::sin(twa);
  pt.heel_deg = -core::rad2deg(best.phi);
  pt.leeway_deg = leeway_deg;
  pt.rudder_deg = core::rad2deg(best.sigma);
  pt.boom_deg = best_deg;
  pt.aws_mps = best.aws;
  pt.awa_deg = std::abs(core::rad2deg(std::atan2(best.awa_y, best.awa_x)));
  pt.froude = best.u / std::sqrt(m.params().g * m.params().L_WL);
  return pt;
}

void check_polar_request(const sim::Scenario& sc, const PolarSettings& settings) {
  // Written with ! so that NaN, which fails every comparison, is refused too.
  const auto check = [](const std::vector<double>& axis, const char* name, double lo, double hi, const char* unit) {
    for (const double v : axis)
      if (!(v >= lo && v <= hi))
        throw core::InputError(
            fmt::format("polar: {} = {:g} is outside the allowed range [{:g}, {:g}] {}", name, v, lo, hi, unit));
  };
  if (settings.tws_kn.empty()) throw core::InputError("polar: needs at least one true wind speed (--tws)");
  check(settings.tws_kn, "--tws", 0.5, 60.0, "kn");
  check(settings.twa_deg, "--twa", 0.0, 180.0, "deg");
  if (!sc.boat.holds<w4::Params>()) (void)polar_point(sc, 1, 90, settings);  // throws the message
}

Polar compute_polar(const sim::Scenario& sc, const PolarSettings& settings, const sim::Progress* progress) {
  check_polar_request(sc, settings);
  Polar p;
  p.scenario = sc.source;
  p.boat_preset = sc.boat_preset;
  p.tws_kn = settings.tws_kn;
  p.twa_deg = settings.twa_deg;
  if (p.twa_deg.empty())
    for (int a = 30; a <= 180; a += 5) p.twa_deg.push_back(a);
  // Routing programs read the table's first row and column as increasing axes: given in any
  // order, each value once.
  for (auto* axis : {&p.tws_kn, &p.twa_deg}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  const std::size_t n = p.tws_kn.size() * p.twa_deg.size();
  p.points.resize(n);
  unsigned jobs = settings.jobs ? settings.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, n));
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report_mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      if (sim::stop_requested(progress)) return;
      try {
        p.points[i] = polar_point(sc, p.tws_kn[i % p.tws_kn.size()], p.twa_deg[i / p.tws_kn.size()], settings);
      } catch (...) {
        const std::lock_guard lock(report_mutex);
        if (!error) error = std::current_exception();
        next = n;
        return;
      }
      const std::size_t d = ++done;
      if (progress) {
        const std::lock_guard lock(report_mutex);
        progress->tell(static_cast<double>(d), static_cast<double>(n));
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (done < n) throw sim::Interrupted("polar interrupted");
  return p;
}

VmgBest best_vmg(const Polar& p, std::size_t i_tws) {
  VmgBest b;
  double up = 0.0, down = 0.0;
  for (std::size_t i = 0; i < p.twa_deg.size(); ++i) {
    const PolarPoint& pt = p.at(i, i_tws);
    if (!pt.ok) continue;
    if (p.twa_deg[i] < 90 && pt.vmg_mps > up) up = pt.vmg_mps, b.upwind = static_cast<int>(i);
    if (p.twa_deg[i] > 90 && -pt.vmg_mps > down) down = -pt.vmg_mps, b.downwind = static_cast<int>(i);
  }
  return b;
}

std::string polar_csv(const Polar& p) {
  std::string out = "twa/tws";
  for (double t : p.tws_kn) out += fmt::format("\t{:g}", t);
  out += "\n";
  for (std::size_t i = 0; i < p.twa_deg.size(); ++i) {
    out += fmt::format("{:g}", p.twa_deg[i]);
    for (std::size_t j = 0; j < p.tws_kn.size(); ++j) {
      const PolarPoint& pt = p.at(i, j);
      out += fmt::format("\t{:.2f}", pt.ok ? std::max(0.0, pt.speed_mps / kMpsPerKnot) : 0.0);
    }
    out += "\n";
  }
  return out;
}

std::string polar_json(const Polar& p, const PolarSettings& s) {
  nlohmann::ordered_json j;
  j["scenario"] = p.scenario;
  j["boat_preset"] = p.boat_preset;
  j["method"] = "4-DOF time simulation in steady wind (log profile, TWS at 10 m, no gusts), heading held by a PD "
                "autopilot, boom angle searched for the highest steady surge speed";
  j["settings"] = {{"control_dt_s", s.control_dt_s}, {"kp", s.kp}, {"kd_s", s.kd_s}, {"window_s", s.window_s},
                   {"settled_mps", s.settled_mps}, {"max_evaluation_s", s.max_evaluation_s},
                   {"scan_step_deg", s.scan_step_deg}, {"boom_max_deg", s.boom_max_deg}, {"trim_tolerance_deg", s.trim_tolerance_deg},
                   {"fast_start_mps", s.fast_start_mps}};
  j["tws_kn"] = p.tws_kn;
  j["twa_deg"] = p.twa_deg;
  auto& points = j["points"] = nlohmann::ordered_json::array();
  for (const auto& pt : p.points)
    points.push_back({{"tws_kn", pt.tws_kn}, {"twa_deg", pt.twa_deg}, {"ok", pt.ok}, {"note", pt.note},
                      {"speed_kn", pt.speed_mps / kMpsPerKnot}, {"speed_mps", pt.speed_mps},
                      {"vmg_kn", pt.vmg_mps / kMpsPerKnot}, {"froude", pt.froude}, {"heel_deg", pt.heel_deg},
                      {"leeway_deg", pt.leeway_deg}, {"rudder_weather_helm_deg", pt.rudder_deg},
                      {"boom_deg", pt.boom_deg}, {"aws_mps", pt.aws_mps}, {"awa_deg", pt.awa_deg},
                      {"simulated_s", pt.simulated_s}, {"trims_tried", pt.evaluations}});
  auto& vmg = j["best_vmg"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < p.tws_kn.size(); ++k) {
    const VmgBest b = best_vmg(p, k);
    vmg.push_back({{"tws_kn", p.tws_kn[k]},
                   {"upwind_twa_deg", b.upwind >= 0 ? nlohmann::ordered_json(p.twa_deg[b.upwind]) : nullptr},
                   {"downwind_twa_deg", b.downwind >= 0 ? nlohmann::ordered_json(p.twa_deg[b.downwind]) : nullptr}});
  }
  return j.dump(2) + "\n";
}

void write_polar(const std::string& out_dir, const Polar& p, const PolarSettings& s) {
  std::filesystem::create_directories(out_dir + "/figures");
  const auto write = [](const std::string& path, const std::string& text) {
    io::AtomicFile f(path);
    f.stream() << text;
    f.finish();
    f.publish();
  };
  write(out_dir + "/polar.csv", polar_csv(p));
  write(out_dir + "/polar.json", polar_json(p, s));

  // Speed against angle in polar coordinates, the bow up and the wind from the top: one curve
  // per wind speed (starboard half, as polars are drawn), the best VMG angles as points.
  // Comma-separated, as png_preamble sets gnuplot's datafile separator.
  std::string data = "# twa_deg,speed_kn (one block per tws)\n";
  std::string marks = "# twa_deg,speed_kn,tws_kn\n";
  double top = 1.0;
  // A wind speed with no point to draw gets no data block: gnuplot's `index` counts only blocks
  // with data, so an empty one would shift every later curve onto the wrong wind speed.
  std::vector<int> block_of(p.tws_kn.size(), -1);
  int blocks = 0;
  for (std::size_t k = 0; k < p.tws_kn.size(); ++k) {
    std::string rows;
    for (std::size_t i = 0; i < p.twa_deg.size(); ++i) {
      const PolarPoint& pt = p.at(i, k);
      const double kn = pt.speed_mps / kMpsPerKnot;
      if (!pt.ok || kn < 0.05) continue;  // the no-go zone: no curve there
      top = std::max(top, kn);
      rows += fmt::format("{:g},{:.4f}\n", p.twa_deg[i], kn);
    }
    if (!rows.empty()) {
      block_of[k] = blocks++;
      data += fmt::format("# tws {:g} kn\n", p.tws_kn[k]) + rows + "\n\n";
    }
    const VmgBest b = best_vmg(p, k);
    for (int i : {b.upwind, b.downwind})
      if (i >= 0) marks += fmt::format("{:g},{:.4f},{:g}\n", p.twa_deg[i], p.at(i, k).speed_mps / kMpsPerKnot, p.tws_kn[k]);
  }
  const std::string dat = out_dir + "/figures/polar.dat", vmg = out_dir + "/figures/polar_vmg.dat";
  write(dat, data);
  write(vmg, marks);
  const double rmax = std::ceil(top);
  std::string gp = report::png_preamble(out_dir + "/figures/polar.png", 800, 900);
  gp += fmt::format(
      "set title \"Polar of {}\\n4-DOF model, sail trimmed for speed\" noenhanced\n"
      "set polar\nset angles degrees\nset theta top clockwise\nset trange [0:180]\n"
      "set rrange [0:{:g}]\nset rtics 1\nset ttics 0,15,180\nset grid polar 15\nunset border\n"
      "set xrange [-0.6:{:g}]\nset yrange [-{:g}:{:g}]\nset size ratio -1\nunset xtics\nunset ytics\n"
      "set key outside right top title 'true wind speed'\n"
      "set label 1 'true wind angle (deg) on the rim, boat speed (kn) along the radius' at screen 0.03, screen 0.02\n",
      p.boat_preset.empty() ? p.scenario : p.boat_preset, rmax, rmax * 1.05, rmax * 1.05, rmax * 1.05);
  gp += "plot ";
  for (std::size_t k = 0; k < p.tws_kn.size(); ++k)
    gp += block_of[k] >= 0 ? fmt::format("{} index {} using 1:2 with linespoints pt 7 ps 0.5 lw 2 title '{:g} kn', ",
                                         report::gp_quote(dat), block_of[k], p.tws_kn[k])
                           : fmt::format("keyentry with lines lc rgb 'gray' title '{:g} kn: no steady point', ",
                                         p.tws_kn[k]);
  gp += fmt::format("{} using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'best VMG (up- and downwind)'\n",
                    report::gp_quote(vmg));
  report::run_gnuplot(out_dir + "/figures/polar.gp", gp);
}

}  // namespace leeway::study
