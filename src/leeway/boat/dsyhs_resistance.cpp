#include "leeway/boat/dsyhs_resistance.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "leeway/core/csv_table.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"

namespace leeway::boat::dsyhs {

namespace {

// The Froude column: starts at 0 (rest) and increases, so that a lookup below the first
// tabulated speed interpolates toward zero resistance rather than holding the first value.
std::vector<double> froude_column(const core::CsvTable& csv, const std::string& path) {
  std::vector<double> fn = csv.column("Fn");
  if (fn.size() < 2 || fn.front() != 0.0)
    throw core::InputError(fmt::format("{}: the Fn column must start at 0 and hold at least two rows", path));
  for (std::size_t i = 1; i < fn.size(); ++i)
    if (!(fn[i] > fn[i - 1]))
      throw core::InputError(fmt::format("{}: Fn must increase ({} after {})", csv.where(i), fn[i], fn[i - 1]));
  return fn;
}

template <std::size_t N>
void read_columns(const core::CsvTable& csv, char prefix, std::array<std::vector<double>, N>& out) {
  for (std::size_t j = 0; j < N; ++j) out[j] = csv.column(fmt::format("{}{}", prefix, j));
}

double interpolate(const core::Grid& grid, const std::vector<double>& y, double x) {
  const core::GridPosition g = grid.locate(x);
  return y[g.index] + g.weight * (y[g.index + 1] - y[g.index]);
}

}  // namespace

UprightTable read_upright_table(const std::string& path) {
  const auto csv = core::parse_csv(core::read_data_file(path), path);
  UprightTable t;
  t.Fn = froude_column(csv, path);
  read_columns(csv, 'a', t.a);
  return t;
}

HeelTable read_heel_table(const std::string& path) {
  const auto csv = core::parse_csv(core::read_data_file(path), path);
  HeelTable t;
  t.Fn = froude_column(csv, path);
  read_columns(csv, 'u', t.u);
  return t;
}

std::vector<RatioCheck> hull_ratios(const Hull& h) {
  const double cube = std::cbrt(h.V_c);
  return {
      {"L_WL/B_WL", h.L_WL / h.B_WL, 2.73, 5.88},
      {"B_WL/T_c", h.B_WL / h.T_c, 2.46, 19.38},
      {"L_WL/V_c^(1/3)", h.L_WL / cube, 4.34, 8.50},
      {"LCB_fpp", h.LCB_fpp, 0.500, 0.582},
      {"LCF_fpp", h.LCF_fpp, 0.518, 0.595},
      {"C_p", h.C_p, 0.52, 0.60},
      {"C_m", h.C_m, 0.65, 0.79},
      {"A_w/V_c^(2/3)", h.A_w / (cube * cube), 3.78, 12.67},
  };
}

std::string outside_series(const Hull& h) {
  std::string out;
  for (const auto& r : hull_ratios(h))
    if (!r.inside())
      out += fmt::format("{}{} = {:.4g} outside [{:g}, {:g}]", out.empty() ? "" : "; ", r.name, r.value, r.min, r.max);
  return out;
}

double upright_coefficient_at_node(const UprightTable& t, const Hull& h, std::size_t i) {
  const auto& a = t.a;
  const double cube = std::cbrt(h.V_c);
  return a[0][i] + (a[1][i] * h.LCB_fpp + a[2][i] * h.C_p + a[3][i] * cube * cube / h.A_w +
                    a[4][i] * h.B_WL / h.L_WL + a[5][i] * h.LCB_fpp / h.LCF_fpp +
                    a[6][i] * h.B_WL / h.T_c + a[7][i] * h.C_m) *
                       cube / h.L_WL;
}

double heel_coefficient_at_node(const HeelTable& t, const Hull& h, std::size_t i) {
  const auto& u = t.u;
  const double bt = h.B_WL / h.T_c;
  const double lcb = 100.0 * (0.5 - h.LCB_fpp);  // % of L_WL from midship, negative aft
  return 1e-3 * (u[0][i] + u[1][i] * h.L_WL / h.B_WL + u[2][i] * bt + u[3][i] * bt * bt + u[4][i] * lcb +
                 u[5][i] * lcb * lcb);
}

double heel_factor(double phi_rad) { return 6.0 * std::pow(std::abs(phi_rad), 1.7); }

Resistance::Resistance(const Hull& h, const UprightTable& upright, const HeelTable& heel, double rho_w, double g) {
  if (const std::string out = outside_series(h); !out.empty())
    throw core::InputError(fmt::format(
        "residuary resistance: the hull lies outside the Delft series the regression is fitted to ({}); "
        "it would extrapolate: correct the hull parameters or turn residuary.model to \"none\"",
        out));
  const double weight = h.V_c * rho_w * g;
  upright_ = core::Grid(upright.Fn, "residuary upright Fn");
  heel_ = core::Grid(heel.Fn, "residuary heel Fn");
  for (std::size_t i = 0; i < upright.Fn.size(); ++i)
    upright_N_.push_back(std::max(0.0, weight * upright_coefficient_at_node(upright, h, i)));
  for (std::size_t i = 0; i < heel.Fn.size(); ++i)
    heel20_N_.push_back(std::max(0.0, weight * heel_coefficient_at_node(heel, h, i)));
  inv_sqrt_gL_ = 1.0 / std::sqrt(g * h.L_WL);
}

double Resistance::upright(double speed) const { return interpolate(upright_, upright_N_, froude(speed)); }

double Resistance::heel_delta(double speed, double phi_rad) const {
  return interpolate(heel_, heel20_N_, froude(speed)) * heel_factor(phi_rad);
}

double Resistance::surge_force(double speed, double phi_rad) const {
  const double r = upright(speed) + heel_delta(speed, phi_rad);
  return speed >= 0.0 ? -r : r;
}

Options read_options(core::ParamReader& r) {
  Options o;
  o.on = r.string("model", {"none", "dsyhs"}, std::string("none")) == "dsyhs";
  if (o.on) {
    o.V_c = r.number("V_c", 1e-6, 1e6, "m^3");
    o.LCB_fpp = r.number("LCB_fpp", 0.0, 1.0, "-");
    o.LCF_fpp = r.number("LCF_fpp", 0.0, 1.0, "-");
    o.C_p = r.number("C_p", 0.0, 1.0, "-");
    o.C_m = r.number("C_m", 0.0, 1.0, "-");
    o.A_w = r.number("A_w", 1e-6, 1e6, "m^2");
    const auto table = [&](const char* key, auto&& load) {
      const std::string path = r.data_file(key);
      try {
        load(path);
      } catch (const core::InputError& e) {
        throw core::InputError(fmt::format("{}: {} = \"{}\": {}", r.where(key), r.dotted(key), path, e.what()));
      }
      return path;
    };
    o.upright_table = table("upright_table", [](const std::string& p) { read_upright_table(p); });
    o.heel_table = table("heel_table", [](const std::string& p) { read_heel_table(p); });
  }
  r.reject_unknown();
  return o;
}

std::vector<ParamInfo> option_info() {
  // The ranges read_options accepts; the Delft series' own ranges are checked on the ratios.
  constexpr double text = std::numeric_limits<double>::quiet_NaN();
  return {
      {"residuary.model", "text", text, text, "\"none\" (default: friction only) or \"dsyhs\" (Delft series)"},
      {"residuary.V_c", "m^3", 1e-6, 1e6, "canoe-body displaced volume (no keel, no rudder)"},
      {"residuary.LCB_fpp", "-", 0.0, 1.0, "centre of buoyancy, fraction of L_WL aft of the bow (series 0.500-0.582)"},
      {"residuary.LCF_fpp", "-", 0.0, 1.0, "centre of flotation, the same (series 0.518-0.595)"},
      {"residuary.C_p", "-", 0.0, 1.0, "prismatic coefficient (series 0.52-0.60)"},
      {"residuary.C_m", "-", 0.0, 1.0, "midship-section coefficient (series 0.65-0.79)"},
      {"residuary.A_w", "m^2", 1e-6, 1e6, "waterplane area"},
      {"residuary.upright_table", "text", text, text, "CSV of Keuning-Katgert 2008 a0..a7 per Fn"},
      {"residuary.heel_table", "text", text, text, "CSV of Keuning-Sonnenberg 1998 u0..u5 per Fn"},
  };
}

Hull hull_of(const Options& o, double L_WL, double B_WL, double T_c) {
  return {L_WL, B_WL, T_c, o.V_c, o.LCB_fpp, o.LCF_fpp, o.C_p, o.C_m, o.A_w};
}

Resistance make_resistance(const Options& o, double L_WL, double B_WL, double T_c, double rho_w, double g) {
  return {hull_of(o, L_WL, B_WL, T_c), read_upright_table(o.upright_table), read_heel_table(o.heel_table), rho_w, g};
}

}  // namespace leeway::boat::dsyhs
