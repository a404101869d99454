// leeway polar: the polar diagram of a scenario's boat (study/polar.hpp does the work).

#include "polar_command.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/study/polar.hpp"

namespace leeway::cli {

CLI::App* add_polar_command(CLI::App& app, PolarOptions& o) {
  auto* c = app.add_subcommand("polar", "Polar diagram of a scenario's boat from its dynamic model: DIR/polar.csv "
                                        "(routing format), polar.json, figures/polar.png");
  c->add_option("scenario", o.scenario, "Scenario file or built-in name whose boat is sailed (default: " + o.scenario + ")");
  c->add_option("--set", o.overrides, "Override a scenario value: key=value (repeatable)")->allow_extra_args(false);
  c->add_option("--tws", o.tws_kn, "True wind speeds at 10 m in knots (default: 4 6 8 12 16)")
      ->check(CLI::Range(0.5, 60.0));
  c->add_option("--twa", o.twa_deg, "True wind angles in degrees (default: 30 to 180 in steps of 5)")
      ->check(CLI::Range(0.0, 180.0));
  c->add_option("--out", o.out_dir, "Output folder (default: out)");
  c->add_option("--jobs", o.jobs, "Points in parallel (default 0: one per core); results do not depend on it");
  return c;
}

int polar_command(const PolarOptions& o, const sim::Progress* progress) {
  const sim::Scenario sc = io::load_scenario(o.scenario, o.overrides);
  study::PolarSettings s;
  s.tws_kn = o.tws_kn;
  s.twa_deg = o.twa_deg;
  s.jobs = o.jobs;
  study::check_polar_request(sc, s);  // before the folder is made: a refused request leaves nothing
  std::filesystem::create_directories(o.out_dir);
  const io::FolderLock lock(o.out_dir);
  const auto start = std::chrono::steady_clock::now();
  const study::Polar p = study::compute_polar(sc, s, progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  study::write_polar(o.out_dir, p, s);
  int failed = 0;
  for (const auto& pt : p.points) failed += pt.ok ? 0 : 1;
  fmt::print("polar of {} ({}): {} points in {:.1f} s, {} not steady or not held (written 0)\n", sc.name,
             sc.boat_preset, p.points.size(), wall, failed);
  for (std::size_t k = 0; k < p.tws_kn.size(); ++k) {
    const auto b = study::best_vmg(p, k);
    double fastest = 0, at = 0;
    bool any = false;
    for (std::size_t i = 0; i < p.twa_deg.size(); ++i)
      if (p.at(i, k).ok && (!any || p.at(i, k).speed_mps > fastest)) {
        any = true;
        fastest = p.at(i, k).speed_mps;
        at = p.twa_deg[i];
      }
    if (!any) {
      fmt::print("  {:>4g} kn: no steady point\n", p.tws_kn[k]);
      continue;
    }
    fmt::print("  {:>4g} kn: fastest {:.2f} kn at {:g} deg; best VMG upwind at {}, downwind at {}\n", p.tws_kn[k],
               fastest * 3600 / 1852, at, b.upwind >= 0 ? fmt::format("{:g} deg", p.twa_deg[b.upwind]) : "-",
               b.downwind >= 0 ? fmt::format("{:g} deg", p.twa_deg[b.downwind]) : "-");
  }
  fmt::print("  wrote {0}/polar.csv, {0}/polar.json, {0}/figures/polar.png\n", o.out_dir);
  return 0;
}

}  // namespace leeway::cli
