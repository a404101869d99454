// leeway._leeway: the compiled part of the Python module. It binds the stepping simulator
// (sim/simulator.hpp), the batch simulator (sim/batch_simulator.hpp), the scenario loader and
// the sweep's table (study/sweep.hpp, read only); python/leeway/ adds the pure-Python parts
// (Scenario with parameters as attributes, the Gymnasium environment, sweeps on executors).
//
// Units inside are SI and radians, as in the C++ library; run() returns trajectory.csv's columns
// with trajectory.csv's units (degrees where the column name says so). Every check that could
// let bad input reach the physics (shapes, NaN commands, unknown keys) raises a Python exception.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/mission/referee.hpp"
#include "leeway/sim/mission_observer.hpp"
#include "leeway/sim/batch_simulator.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/registry.hpp"
#include "leeway/sim/scenario.hpp"
#include "leeway/sim/simulator.hpp"
#include "leeway/study/sweep.hpp"
#include "leeway/version.hpp"

namespace py = pybind11;
using namespace leeway;

namespace {

// --- Scenarios ---------------------------------------------------------------------------------

// A Python dict {"wind.from_deg": 310, ...} as the loader's "key=value" strings, each value in
// TOML syntax (so the loader's own checks and messages apply).
std::string toml_value(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    const double d = v.cast<double>();
    if (!std::isfinite(d))
      throw py::value_error(fmt::format("override {}: {} is not a finite number", key, d));
    return fmt::format("{}", d);  // shortest round trip, with a '.' or exponent when needed
  }
  if (py::isinstance<py::str>(v)) {
    std::string s = v.cast<std::string>(), out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      if (c == '\n') { out += "\\n"; continue; }
      out += c;
    }
    return out + '"';
  }
  // numpy scalars and anything else that is a number
  if (py::hasattr(v, "__float__") && !py::hasattr(v, "__len__")) return toml_value(py::float_(v.cast<double>()), key);
  throw py::type_error(fmt::format("override {}: {} is neither a number, a bool nor a string", key,
                                   py::repr(v).cast<std::string>()));
}

std::vector<std::string> to_overrides(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (auto item : overrides.cast<py::dict>()) {
      const std::string key = py::str(item.first).cast<std::string>();
      // "key=value" is split at its first '=': a key holding one would be read as another key.
      if (key.find('=') != std::string::npos)
        throw py::value_error(fmt::format("overrides: the key {} holds '=': give the dotted key alone, e.g. "
                                          "{{\"wind.from_deg\": 300}}",
                                          py::repr(item.first).cast<std::string>()));
      out.push_back(key + "=" + toml_value(item.second, key));
    }
    return out;
  }
  // A list of "key=value" strings, as on the command line.
  for (auto item : overrides) out.push_back(py::str(item).cast<std::string>());
  return out;
}

std::string controller_kind(const sim::Scenario& s) { return s.controller.kind; }

// --- Observations and trajectories ---------------------------------------------------------------

py::array_t<double> observation_array(const boat::Observation& o) {
  py::array_t<double> a(sim::kObservationSize);
  sim::observation_to_values(o, a.mutable_data());
  return a;
}

// trajectory.csv's columns (names and units as there, values unrounded).
constexpr const char* kTrajectoryColumns[] = {
    "t_s", "north_m", "east_m", "heading_deg", "course_deg", "drift_deg", "speed_mps",
    "surge_mps", "sway_mps", "speed_water_mps", "roll_deg", "roll_rate_dps", "yaw_rate_dps",
    "rudder_deg", "sail_deg", "rudder_cmd_deg", "sail_cmd_deg", "apparent_wind_speed_mps",
    "apparent_wind_angle_deg", "true_wind_speed_mps", "true_wind_from_deg"};
constexpr std::size_t kTrajectoryWidth = std::size(kTrajectoryColumns);

void trajectory_row(const boat::Observation& o, const boat::Command& c, double* r) {
  using core::compass_deg;
  using core::rad2deg;
  const double v[kTrajectoryWidth] = {
      o.t_s, o.north_m, o.east_m, compass_deg(o.heading_rad, 4), compass_deg(o.course_rad, 4),
      rad2deg(boat::drift_angle(o)), o.speed_over_ground_mps, o.surge_mps, o.sway_mps,
      std::hypot(o.surge_water_mps, o.sway_water_mps), rad2deg(o.roll_rad), rad2deg(o.roll_rate_rps),
      rad2deg(o.yaw_rate_rps), rad2deg(o.rudder_rad), rad2deg(o.sail_rad), rad2deg(c.rudder_rad),
      rad2deg(c.sail_rad), o.apparent_wind_speed_mps, rad2deg(o.apparent_wind_angle_rad),
      o.true_wind_speed_mps, compass_deg(o.true_wind_from_rad, 4)};
  for (std::size_t i = 0; i < kTrajectoryWidth; ++i) r[i] = v[i];
}

// The recording as {column: array}, wrapped in leeway.Trajectory (a dict with to_pandas()).
py::object recording_to_python(const sim::Recording& rec) {
  const std::size_t n = rec.rows.size();
  std::vector<py::array_t<double>> cols;
  std::vector<double*> ptr;
  for (std::size_t c = 0; c < kTrajectoryWidth; ++c) {
    cols.emplace_back(n);
    ptr.push_back(cols.back().mutable_data());
  }
  double row[kTrajectoryWidth];
  for (std::size_t r = 0; r < n; ++r) {
    trajectory_row(rec.rows[r].obs, rec.rows[r].command, row);
    for (std::size_t c = 0; c < kTrajectoryWidth; ++c) ptr[c][r] = row[c];
  }
  py::dict d;
  for (std::size_t c = 0; c < kTrajectoryWidth; ++c) d[kTrajectoryColumns[c]] = cols[c];
  if (!rec.forces.empty() && rec.forces.size() == n) {
    const auto& f0 = rec.forces.front();
    for (std::size_t p = 0; p < f0.n_parts; ++p)
      for (std::size_t k = 0; k < f0.n_dof; ++k) {
        py::array_t<double> a(n);
        double* q = a.mutable_data();
        for (std::size_t r = 0; r < n; ++r) q[r] = rec.forces[r].values[p][k];
        d[py::str(fmt::format("{}_{}_{}", f0.part_names[p], f0.dofs[k].name, f0.dofs[k].unit))] = a;
      }
  }
  return py::module_::import("leeway._trajectory").attr("Trajectory")(d);
}

py::dict forces_to_python(const boat::ForceBreakdown& f) {
  py::dict d;
  for (std::size_t p = 0; p < f.n_parts; ++p)
    for (std::size_t k = 0; k < f.n_dof; ++k)
      d[py::str(fmt::format("{}_{}_{}", f.part_names[p], f.dofs[k].name, f.dofs[k].unit))] = f.values[p][k];
  return d;
}

// --- A controller written in Python ---------------------------------------------------------------

double command_number(const py::handle& h, const char* what) {
  try {
    if (py::isinstance<py::str>(h) || py::isinstance<py::bytes>(h)) throw py::cast_error();
    return h.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(fmt::format("the controller returned {} = {}: give a number (rad)", what,
                                      py::repr(h).cast<std::string>()));
  }
}

boat::Command to_command(const py::object& r) {
  double rudder = 0, sail = 0;
  if (py::isinstance<boat::Command>(r)) {
    const auto c = r.cast<boat::Command>();
    rudder = c.rudder_rad;
    sail = c.sail_rad;
  } else if (py::isinstance<py::dict>(r)) {
    const auto d = r.cast<py::dict>();
    if (!d.contains("rudder") || !d.contains("sail") || d.size() != 2)
      throw py::value_error("the controller returned a dict: it must have exactly the keys 'rudder' and 'sail' (rad)");
    rudder = command_number(d["rudder"], "rudder");
    sail = command_number(d["sail"], "sail");
  } else {
    if (!py::isinstance<py::sequence>(r) || py::isinstance<py::str>(r) || py::len(r) != 2)
      throw py::value_error(fmt::format("the controller returned {}: give (rudder, sail) in rad, a dict or a "
                                        "leeway.Command", py::repr(r).cast<std::string>()));
    const auto seq = py::reinterpret_borrow<py::sequence>(r);
    rudder = command_number(seq[0], "rudder");
    sail = command_number(seq[1], "sail");
  }
  if (!std::isfinite(rudder) || !std::isfinite(sail))
    throw py::value_error(fmt::format("the controller returned rudder = {}, sail = {}: commands must be finite (rad)",
                                      rudder, sail));
  return {rudder, sail};
}

// Calls `fn(observation)` at every control period (a callable, or an object with update(obs, dt)).
// Its memory lives in Python, outside snapshots: restore() does not rewind it; reset() calls its
// reset() when it has one.
class PyController final : public control::ControllerBase {
 public:
  explicit PyController(py::object fn) : fn_(std::move(fn)) {
    if (py::hasattr(fn_, "update")) update_ = fn_.attr("update"), with_dt_ = true;
    else if (PyCallable_Check(fn_.ptr())) update_ = fn_;
    else throw py::type_error("controller: give a callable obs -> (rudder, sail), or an object with update(obs, dt)");
  }
  boat::Command update(const boat::Observation& obs, double dt_s) override {
    py::gil_scoped_acquire gil;
    py::object r = with_dt_ ? update_(obs, dt_s) : update_(obs);
    return to_command(r);
  }
  void reset() {
    if (py::hasattr(fn_, "reset")) fn_.attr("reset")();
  }
  const py::object& object() const { return fn_; }

 private:
  py::object fn_, update_;
  bool with_dt_ = false;
};

// --- The simulator ---------------------------------------------------------------------------------

std::string status_name(sim::Status s) {
  switch (s) {
    case sim::Status::kRunning: return "running";
    case sim::Status::kFinished: return "finished";
    case sim::Status::kFailed: return "failed";
  }
  return "?";
}

sim::Scenario scenario_of(const py::object& s, const py::object& overrides) {
  py::object native = s;
  if (py::hasattr(s, "_native")) native = s.attr("_native");
  if (py::isinstance<sim::Scenario>(native)) {
    auto sc = native.cast<sim::Scenario>();
    if (!overrides.is_none() && py::len(overrides) > 0)
      throw py::value_error("overrides: give them to leeway.load_scenario (or set them on the Scenario), "
                            "not with a loaded scenario");
    return sc;
  }
  if (py::isinstance<py::str>(native) || py::isinstance(native, py::module_::import("os").attr("PathLike")))
    return io::load_scenario(py::str(native).cast<std::string>(), to_overrides(overrides));
  throw py::type_error("scenario: give a built-in name, a file path or a leeway.Scenario");
}

// --- Missions --------------------------------------------------------------------------------

py::dict point_dict(const mission::Point& p) {
  py::dict d;
  d["north_m"] = p.north_m;
  d["east_m"] = p.east_m;
  return d;
}

// The mission as the loader made it (north/east in m, latitudes and longitudes converted), so a
// Python controller can sail it.
py::dict mission_dict(const mission::Mission& m) {
  py::dict d;
  d["task"] = mission::to_string(m.task);
  py::list legs;
  for (const auto& leg : m.legs) {
    py::dict l;
    switch (leg.kind) {
      case mission::Leg::Kind::kWaypoint:
        l["kind"] = "waypoint";
        l["at"] = point_dict(leg.at);
        break;
      case mission::Leg::Kind::kMark:
        l["kind"] = "mark";
        l["at"] = point_dict(leg.at);
        l["side"] = leg.side == mission::Side::kPort ? "port" : "starboard";
        break;
      case mission::Leg::Kind::kLine:
        l["kind"] = "line";
        l["a"] = point_dict(leg.line.a);
        l["b"] = point_dict(leg.line.b);
        break;
    }
    legs.append(l);
  }
  d["legs"] = legs;
  d["acceptance_radius_m"] = m.acceptance_radius_m;
  if (m.task == mission::Task::kStationKeeping) {
    py::dict st;
    st["anchor"] = point_dict(m.station.anchor);
    st["radius_m"] = m.station.radius_m;
    st["window_s"] = m.station.window_s;
    d["station"] = st;
  }
  if (m.task == mission::Task::kAreaScanning) {
    py::dict a;
    a["corner"] = point_dict(m.area.corner);
    a["north_size_m"] = m.area.north_size_m;
    a["east_size_m"] = m.area.east_size_m;
    a["rows"] = m.area.rows;
    a["columns"] = m.area.columns;
    d["area"] = a;
  }
  d["no_go_deg"] = m.no_go_deg;
  d["time_limit_s"] = m.time_limit_s;
  d["stop_when_done"] = m.stop_when_done;
  return d;
}

// The referee of `leeway run`, fed from Python: the observations in time order, scored as
// summary.json's "mission" block (same keys, same rules).
class PyReferee {
 public:
  PyReferee(const py::object& scenario, const py::object& overrides)
      : scenario_(scenario_of(scenario, overrides)), referee_(scenario_.mission) {
    if (scenario_.mission.task == mission::Task::kNone)
      throw py::value_error(fmt::format("Referee: scenario {} has no [mission] section: nothing to score",
                                        scenario_.source));
  }
  void add(const boat::Observation& o) {
    for (double v : {o.t_s, o.north_m, o.east_m, o.heading_rad, o.true_wind_from_rad})
      if (!std::isfinite(v))
        throw py::value_error(fmt::format("Referee.add: the observation at t = {} s is not finite "
                                          "(t_s, north_m, east_m, heading_rad, true_wind_from_rad)", o.t_s));
    if (added_ && !(o.t_s > last_t_s_))
      throw py::value_error(fmt::format("Referee.add: t = {} s is not after the last observation's {} s "
                                        "(give them in time order)", o.t_s, last_t_s_));
    referee_.add(o);
    added_ = true;
    last_t_s_ = o.t_s;
  }
  py::object score() const {
    return py::module_::import("json").attr("loads")(io::mission_score_json(referee_.score()).dump());
  }
  std::string describe() const { return mission::describe(referee_.score()); }
  bool done() const { return referee_.done(); }
  py::dict mission() const { return mission_dict(scenario_.mission); }

 private:
  sim::Scenario scenario_;
  mission::Referee referee_;
  bool added_ = false;
  double last_t_s_ = 0.0;
};

// A seed from Python, checked as run.seed is: an integer in [0, 2^63 - 1] (None: not given).
std::optional<std::uint64_t> seed_of(const py::handle& s, const char* what) {
  if (s.is_none()) return std::nullopt;
  if (!py::isinstance<py::int_>(s) && !py::hasattr(s, "__index__"))
    throw py::value_error(fmt::format("{}: {} is not an integer", what, py::repr(s).cast<std::string>()));
  const py::int_ v = py::reinterpret_steal<py::int_>(PyNumber_Index(s.ptr()));
  if (!v) throw py::error_already_set();
  const bool in_range = v >= py::int_(0) && v <= py::int_(std::numeric_limits<long long>::max());
  if (!in_range)
    throw py::value_error(fmt::format("{}: {} is outside the allowed range [0, 2^63 - 1]", what,
                                      py::repr(v).cast<std::string>()));
  return static_cast<std::uint64_t>(v.cast<long long>());
}

class PySimulator {
 public:
  PySimulator(const py::object& scenario, const py::object& overrides, const py::object& controller)
      : scenario_(scenario_of(scenario, overrides)), sim_(sim::make_simulator(scenario_)) {
    if (!controller.is_none()) set_controller(controller);
  }

  void reset(const py::object& seed_given, const py::object& state) {
    const std::optional<std::uint64_t> seed = seed_of(seed_given, "reset: seed");
    if (py_controller_) py_controller_->reset();
    if (!state.is_none()) {
      auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(state);
      if (!a || a.ndim() != 1)
        throw py::value_error(fmt::format("reset: state must be a 1-D array of {} values ({})", sim_->state().size(),
                                          state_field_list()));
      for (py::ssize_t i = 0; i < a.size(); ++i)
        if (!std::isfinite(a.data()[i]))
          throw py::value_error(fmt::format("reset: state[{}] ({}) is {}: the start must be finite", i,
                                            sim_->state_fields()[static_cast<std::size_t>(i) < sim_->state().size() ? i : 0].name,
                                            a.data()[i]));
      sim_->reset(seed.value_or(sim_->seed()), std::span<const double>(a.data(), static_cast<std::size_t>(a.size())));
    } else if (seed) {
      sim_->reset(*seed);
    } else {
      sim_->reset();
    }
  }

  std::string step(std::optional<double> rudder, std::optional<double> sail) {
    if (!rudder && !sail) {
      if (!sim_->has_controller())
        throw py::value_error("step(): this simulator has no controller: give step(rudder=..., sail=...) in rad");
      if (py_controller_) return status_name(sim_->step());
      py::gil_scoped_release nogil;
      return status_name(sim_->step());
    }
    const boat::Command c{rudder.value_or(sim_->command().rudder_rad), sail.value_or(sim_->command().sail_rad)};
    if (!std::isfinite(c.rudder_rad) || !std::isfinite(c.sail_rad))
      throw py::value_error(fmt::format("step: rudder = {}, sail = {}: commands must be finite (rad)", c.rudder_rad,
                                        c.sail_rad));
    return status_name(sim_->step(c));
  }

  std::string advance_to(double t_s) {
    if (!std::isfinite(t_s)) throw py::value_error("advance_to: the time must be finite (s)");
    if (!sim_->has_controller()) throw py::value_error("advance_to(): this simulator has no controller");
    return status_name(sim_->advance_to(t_s));
  }

  py::object run(std::optional<double> record_dt_s, bool forces) {
    if (!sim_->has_controller())
      throw py::value_error("run(): this simulator has no controller: step it with step(rudder=..., sail=...)");
    const double period = record_dt_s.value_or(scenario_.run.record_dt_s);
    if (!(period > 0.0) || !std::isfinite(period))
      throw py::value_error(fmt::format("run: record_dt_s = {} must be a positive multiple of dt = {} s", period,
                                        scenario_.run.dt_s));
    const double rows = (sim_->end_time() - sim_->time()) / period + 2;
    sim::Recorder rec(forces, rows < 1e7 ? static_cast<std::size_t>(rows) : 0);
    sim_->add_observer(rec, period);  // std::invalid_argument (ValueError) for a bad period
    // A scenario with a [mission] ends on the instant its task is done, as `leeway run` does.
    std::optional<sim::MissionObserver> mission;
    if (scenario_.mission.task != mission::Task::kNone) {
      mission.emplace(scenario_.mission, std::vector<sim::Observer*>{&rec}, [&rec]() -> std::optional<double> {
        if (rec.recording().rows.empty()) return std::nullopt;
        return rec.recording().rows.back().obs.t_s;
      });
      sim_->add_observer(*mission, scenario_.run.control_dt_s);
    }
    const auto running = [&] { return !sim_->done() && !(mission && mission->stops_the_run()); };
    const auto remove = [&] {
      sim_->remove_observer(rec);
      if (mission) sim_->remove_observer(*mission);
    };
    try {
      // step() until the end is what Simulator::run() does; in chunks, so that Ctrl-C (a signal
      // Python must see with its lock held) stops a long run between chunks.
      while (running()) {
        if (py_controller_) {
          for (int i = 0; i < 2000 && running(); ++i) sim_->step();
        } else {
          py::gil_scoped_release nogil;
          for (int i = 0; i < 2000 && running(); ++i) sim_->step();
        }
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      }
    } catch (...) {
      remove();
      throw;
    }
    remove();
    return recording_to_python(rec.recording());
  }

  void set_controller(const py::object& c) {
    if (c.is_none()) {
      py_controller_ = nullptr;
      sim_->set_controller(nullptr);
      return;
    }
    if (py::isinstance<py::str>(c)) {
      const std::string name = c.cast<std::string>();
      if (name != "builtin")
        throw py::value_error("set_controller: the only name is \"builtin\" (the scenario's own controller)");
      const auto* entry = sim::registry().controller(scenario_.controller.kind);
      if (!entry) throw py::value_error("set_controller(\"builtin\"): the scenario has no [controller]");
      py_controller_ = nullptr;
      sim_->set_controller(entry->make(scenario_.controller));
      return;
    }
    auto pc = std::make_unique<PyController>(c);
    py_controller_ = pc.get();
    sim_->set_controller(std::move(pc));
  }
  py::object controller() const {
    if (py_controller_) return py_controller_->object();
    if (sim_->has_controller()) return py::str("builtin");
    return py::none();
  }

  py::array_t<double> state() const {
    const auto s = sim_->state();
    py::array_t<double> a(static_cast<py::ssize_t>(s.size()));
    std::copy(s.begin(), s.end(), a.mutable_data());
    return a;
  }
  py::dict state_dict() const {
    py::dict d;
    const auto s = sim_->state();
    const auto f = sim_->state_fields();
    for (std::size_t i = 0; i < s.size(); ++i) d[f[i].name] = s[i];
    return d;
  }
  std::vector<std::string> state_fields() const {
    std::vector<std::string> v;
    for (const auto& f : sim_->state_fields()) v.emplace_back(f.name);
    return v;
  }
  std::string state_field_list() const {
    std::string s;
    for (const auto& f : sim_->state_fields()) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
  }

  sim::Simulator& sim() { return *sim_; }
  const sim::Simulator& sim() const { return *sim_; }
  const sim::Scenario& scenario() const { return scenario_; }

 private:
  sim::Scenario scenario_;
  std::unique_ptr<sim::Simulator> sim_;
  PyController* py_controller_ = nullptr;  // owned by sim_
};

// --- The batch -----------------------------------------------------------------------------------

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr std::size_t kMaxBatch = 1000000;

Array as_array(const py::object& o, const char* what) {
  auto a = Array::ensure(o);
  if (!a) throw py::value_error(fmt::format("{}: not convertible to an array of numbers", what));
  return a;
}

class PyBatch {
 public:
  PyBatch(const py::object& scenario, const py::object& overrides, std::optional<std::size_t> n,
          const py::object& seeds, const py::object& initial_states, const py::object& wind_speed_mps,
          const py::object& wind_from_deg) {
    const sim::Scenario sc = scenario_of(scenario, overrides);
    std::size_t count = n.value_or(0);
    std::vector<std::uint64_t> seed_list;
    if (!seeds.is_none()) {
      if (py::isinstance<py::str>(seeds)) throw py::value_error("seeds: give a list of integers, not a string");
      for (auto s : seeds) {
        if (s.is_none()) throw py::value_error("seeds: None is not an integer");
        seed_list.push_back(*seed_of(s, "seeds"));
      }
      if (n && *n != seed_list.size())
        throw py::value_error(fmt::format("seeds: {} seeds for n = {} boats", seed_list.size(), *n));
      count = seed_list.size();
    }
    if (count == 0) throw py::value_error("BatchSimulator: give n >= 1 or a list of seeds");
    // Each boat holds its own model and gust record (tens of kB): a million is already gigabytes.
    if (count > kMaxBatch)
      throw py::value_error(fmt::format("BatchSimulator: n = {} boats, more than the {} allowed", count, kMaxBatch));
    std::vector<sim::BatchBoat> boats(count);
    for (std::size_t k = 0; k < count; ++k) boats[k].seed = seed_list.empty() ? sc.seed + k : seed_list[k];
    fill_column(wind_speed_mps, "wind_speed_mps", boats, 1.0, &sim::BatchBoat::wind_speed_mps);
    fill_column(wind_from_deg, "wind_from_deg", boats, M_PI / 180.0, &sim::BatchBoat::wind_from_rad);
    if (!initial_states.is_none()) {
      auto a = as_array(initial_states, "initial_states");
      auto probe = sim::make_simulator(sc);
      const std::size_t ns = probe->state().size();
      if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != count || static_cast<std::size_t>(a.shape(1)) != ns)
        throw py::value_error(fmt::format("initial_states: shape {} given, ({}, {}) needed (boats x state fields)",
                                          shape_text(a), count, ns));
      for (std::size_t k = 0; k < count; ++k) {
        boats[k].initial_state.assign(a.data() + k * ns, a.data() + (k + 1) * ns);
        for (double v : boats[k].initial_state)
          if (!std::isfinite(v)) throw py::value_error(fmt::format("initial_states[{}]: not finite", k));
      }
    }
    batch_ = std::make_unique<sim::BatchSimulator>(sc, std::move(boats));
  }

  static std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

  static void fill_column(const py::object& o, const char* what, std::vector<sim::BatchBoat>& boats, double scale,
                          double sim::BatchBoat::*field) {
    if (o.is_none()) return;
    auto a = as_array(o, what);
    if (a.ndim() == 0) {
      // NaN is the batch's "the scenario's own wind": given, it is a mistake, as in an array.
      if (!std::isfinite(a.data()[0])) throw py::value_error(fmt::format("{} = {} is not finite", what, a.data()[0]));
      for (auto& b : boats) b.*field = a.data()[0] * scale;
      return;
    }
    if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != boats.size())
      throw py::value_error(fmt::format("{}: shape {} given, ({},) needed (one per boat) or a number", what,
                                        shape_text(a), boats.size()));
    for (std::size_t k = 0; k < boats.size(); ++k) {
      if (!std::isfinite(a.data()[k])) throw py::value_error(fmt::format("{}[{}] is not finite", what, k));
      boats[k].*field = a.data()[k] * scale;
    }
  }

  void step(const py::object& commands) {
    const std::size_t n = batch_->size();
    if (commands.is_none()) {
      if (!batch_->has_controller())
        throw py::value_error("step(): the scenario has no controller: give commands of shape (n, 2) in rad");
      py::gil_scoped_release nogil;
      batch_->step();
      return;
    }
    auto a = as_array(commands, "commands");
    if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != n || a.shape(1) != 2)
      throw py::value_error(fmt::format("commands: shape {} given, ({}, 2) needed: (rudder, sail) in rad per boat",
                                        shape_text(a), n));
    const std::span<const double> c(a.data(), 2 * n);
    py::gil_scoped_release nogil;
    batch_->step(c);  // std::invalid_argument (ValueError) for a command that is not finite
  }

  py::array_t<double> observations(const py::object& out) const {
    return fill(out, sim::kObservationSize, "observations", [&](std::span<double> s) { batch_->observations(s); });
  }
  py::array_t<double> states(const py::object& out) const {
    return fill(out, batch_->state_size(), "states", [&](std::span<double> s) { batch_->states(s); });
  }
  py::array_t<double> commands() const {
    return fill(py::none(), 2, "commands", [&](std::span<double> s) { batch_->commands(s); });
  }
  py::array_t<double> times() const {
    py::array_t<double> a(static_cast<py::ssize_t>(batch_->size()));
    batch_->times({a.mutable_data(), batch_->size()});
    return a;
  }
  py::array_t<std::int8_t> statuses() const {
    py::array_t<std::int8_t> a(static_cast<py::ssize_t>(batch_->size()));
    batch_->statuses({a.mutable_data(), batch_->size()});
    return a;
  }

  void reset_boat(std::size_t k, const py::object& seed_given, const py::object& state,
                  std::optional<double> wind_speed_mps, std::optional<double> wind_from_deg) {
    const std::optional<std::uint64_t> seed = seed_of(seed_given, "reset_boat: seed");
    if (k >= batch_->size()) throw py::index_error(fmt::format("reset_boat: boat {} of a batch of {}", k, batch_->size()));
    sim::BatchBoat b = batch_->setup(k);
    if ((wind_speed_mps && !std::isfinite(*wind_speed_mps)) || (wind_from_deg && !std::isfinite(*wind_from_deg)))
      throw py::value_error("reset_boat: the wind's speed (m/s) and direction (deg) must be finite");
    if (seed) b.seed = *seed;
    if (wind_speed_mps) b.wind_speed_mps = *wind_speed_mps;
    if (wind_from_deg) b.wind_from_rad = *wind_from_deg * M_PI / 180.0;
    if (!state.is_none()) {
      auto a = as_array(state, "state");
      if (a.ndim() != 1 || static_cast<std::size_t>(a.size()) != batch_->state_size())
        throw py::value_error(fmt::format("reset_boat: state of shape {} given, ({},) needed", shape_text(a),
                                          batch_->state_size()));
      b.initial_state.assign(a.data(), a.data() + a.size());
      for (double v : b.initial_state)
        if (!std::isfinite(v)) throw py::value_error("reset_boat: the state must be finite");
    }
    batch_->reset(k, b);
  }

  sim::BatchSimulator& batch() { return *batch_; }
  const sim::BatchSimulator& batch() const { return *batch_; }

 private:
  template <class F>
  py::array_t<double> fill(const py::object& out, std::size_t width, const char* what, F f) const {
    const auto n = static_cast<py::ssize_t>(batch_->size());
    py::array_t<double> a;
    if (out.is_none()) {
      a = py::array_t<double>({n, static_cast<py::ssize_t>(width)});
    } else {
      if (!py::isinstance<py::array_t<double>>(out))
        throw py::value_error(fmt::format("{}: out must be a float64 array of shape ({}, {})", what, n, width));
      a = out.cast<py::array_t<double>>();
      if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != static_cast<py::ssize_t>(width) ||
          !(a.flags() & py::array::c_style) || !a.writeable())
        throw py::value_error(fmt::format("{}: out must be a writable C-contiguous float64 array of shape ({}, {}), not {}",
                                          what, n, width, shape_text(a)));
    }
    f(std::span<double>(a.mutable_data(), static_cast<std::size_t>(n) * width));
    return a;
  }

  std::unique_ptr<sim::BatchSimulator> batch_;
};

// --- Sweeps -----------------------------------------------------------------------------------------

// sweep.csv's lines for `runs` of `axes` (through write_sweep_csv itself, so the bytes are the
// CLI's): the header, then one line per run.
std::vector<std::string> sweep_lines(const std::vector<study::SweepAxis>& axes, const std::vector<study::SweepRun>& runs) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned long> counter{0};
  const fs::path path = fs::temp_directory_path() /
                        fmt::format("leeway-sweep-{}-{}-{}.csv", ::getpid(), counter++,
                                    std::chrono::steady_clock::now().time_since_epoch().count());
  study::write_sweep_csv(path.string(), axes, runs);
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  in.close();
  std::error_code ec;
  fs::remove(path, ec);
  // A message may hold a newline inside its quotes: join lines until the quotes balance.
  std::vector<std::string> rows;
  for (auto& l : lines) {
    if (!rows.empty() && std::count(rows.back().begin(), rows.back().end(), '"') % 2 == 1) rows.back() += "\n" + l;
    else rows.push_back(l);
  }
  return rows;
}

// A snapshot as a tuple and back, for pickling (what comes back is checked by restore()).
py::tuple snapshot_state(const sim::Snapshot& s) {
  return py::make_tuple(s.step, s.state, s.command.rudder_rad, s.command.sail_rad, s.phase_done_step,
                        py::bytes(reinterpret_cast<const char*>(s.controller.data()), s.controller.size()), s.seed,
                        static_cast<int>(s.status), s.failure_time_s, s.failure);
}

sim::Snapshot snapshot_from_state(const py::tuple& t) {
  if (t.size() != 10) throw py::value_error("Snapshot: not a pickled leeway.Snapshot");
  sim::Snapshot s;
  s.step = t[0].cast<long>();
  s.state = t[1].cast<std::vector<double>>();
  s.command = {t[2].cast<double>(), t[3].cast<double>()};
  s.phase_done_step = t[4].cast<long>();
  const std::string b = t[5].cast<std::string>();
  s.controller.resize(b.size());
  std::memcpy(s.controller.data(), b.data(), b.size());
  s.seed = t[6].cast<std::uint64_t>();
  const int st = t[7].cast<int>();
  if (st < 0 || st > 2) throw py::value_error("Snapshot: bad status");
  s.status = static_cast<sim::Status>(st);
  s.failure_time_s = t[8].cast<double>();
  s.failure = t[9].cast<std::string>();
  return s;
}

}  // namespace

PYBIND11_MODULE(_leeway, m) {
  m.doc() = "Leeway's compiled core: the stepping simulator, the batch simulator and the scenario loader.";
  m.attr("__version__") = LEEWAY_VERSION_STRING;

  // core::InputError as leeway.InputError (a ValueError with .file .line .key .value .range),
  // built in Python from the message, which names them.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      py::object cls = py::module_::import("leeway._errors").attr("InputError");
      py::object exc = cls.attr("from_message")(e.what());
      PyErr_SetObject(cls.ptr(), exc.ptr());
    } catch (const core::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<boat::Command>(m, "Command", "Actuator setpoints (rad): rudder + turns the boat to port; sail (boom) + to port.")
      .def(py::init([](double rudder, double sail) { return boat::Command{rudder, sail}; }), py::arg("rudder") = 0.0,
           py::arg("sail") = 0.0, "Command(rudder=0.0, sail=0.0): setpoints in rad.")
      .def_readwrite("rudder", &boat::Command::rudder_rad, "desired rudder angle (rad)")
      .def_readwrite("sail", &boat::Command::sail_rad, "desired boom angle (rad)")
      .def("__repr__", [](const boat::Command& c) { return fmt::format("Command(rudder={}, sail={})", c.rudder_rad, c.sail_rad); })
      .def("__reduce__", [m](const boat::Command& c) {
        return py::make_tuple(m.attr("Command"), py::make_tuple(c.rudder_rad, c.sail_rad));
      });

  auto obs = py::class_<boat::Observation>(
      m, "Observation",
      "What the sensors report (SI units, radians; compass angles clockwise from north). np.asarray(obs) gives "
      "the values in the order of leeway.OBSERVATION_FIELDS.");
#define LEEWAY_OBS(field, doc) obs.def_readonly(#field, &boat::Observation::field, doc)
  LEEWAY_OBS(t_s, "time (s)");
  LEEWAY_OBS(north_m, "position north (m)");
  LEEWAY_OBS(east_m, "position east (m)");
  LEEWAY_OBS(heading_rad, "heading, clockwise from north (rad)");
  LEEWAY_OBS(course_rad, "course over ground, clockwise from north (rad)");
  LEEWAY_OBS(speed_over_ground_mps, "speed over ground (m/s)");
  LEEWAY_OBS(surge_mps, "forward body velocity over ground (m/s)");
  LEEWAY_OBS(surge_accel_mps2, "its rate of change, as an IMU gives it (m/s^2)");
  LEEWAY_OBS(sway_mps, "body velocity over ground to starboard (m/s)");
  LEEWAY_OBS(surge_water_mps, "forward speed through the water (m/s)");
  LEEWAY_OBS(sway_water_mps, "sideways speed through the water (m/s)");
  LEEWAY_OBS(roll_rad, "heel, + to starboard (rad)");
  LEEWAY_OBS(roll_rate_rps, "roll rate (rad/s)");
  LEEWAY_OBS(yaw_rate_rps, "yaw rate (rad/s)");
  LEEWAY_OBS(apparent_wind_speed_mps, "apparent wind speed (m/s)");
  LEEWAY_OBS(apparent_wind_angle_rad, "where the apparent wind comes from, off the bow, + starboard (rad)");
  LEEWAY_OBS(true_wind_speed_mps, "true wind speed (m/s)");
  LEEWAY_OBS(true_wind_from_rad, "where the true wind comes from, clockwise from north (rad)");
  LEEWAY_OBS(rudder_rad, "rudder position (rad)");
  LEEWAY_OBS(sail_rad, "boom position (rad)");
#undef LEEWAY_OBS
  obs.def("__reduce__", [](const boat::Observation& o) {
    return py::make_tuple(py::module_::import("leeway._rebuild").attr("observation"), py::make_tuple(observation_array(o)));
  });
  m.def("_observation_from_values", [](const Array& a) {
    if (a.ndim() != 1 || a.size() != static_cast<py::ssize_t>(sim::kObservationSize))
      throw py::value_error("Observation: 20 values needed");
    const double* v = a.data();
    boat::Observation o;
    double* fields[] = {&o.t_s, &o.north_m, &o.east_m, &o.heading_rad, &o.course_rad, &o.speed_over_ground_mps,
                        &o.surge_mps, &o.surge_accel_mps2, &o.sway_mps, &o.surge_water_mps, &o.sway_water_mps,
                        &o.roll_rad, &o.roll_rate_rps, &o.yaw_rate_rps, &o.apparent_wind_speed_mps,
                        &o.apparent_wind_angle_rad, &o.true_wind_speed_mps, &o.true_wind_from_rad, &o.rudder_rad,
                        &o.sail_rad};  // the order of observation_to_values
    for (std::size_t i = 0; i < sim::kObservationSize; ++i) *fields[i] = v[i];
    return o;
  });
  obs.def("to_numpy", &observation_array, "The values as a float64 array in the order of OBSERVATION_FIELDS.")
      .def("__array__", [](const boat::Observation& o, py::object, py::object) { return observation_array(o); },
           py::arg("dtype") = py::none(), py::arg("copy") = py::none())
      .def("to_dict", [](const boat::Observation& o) {
        py::dict d;
        double v[sim::kObservationSize];
        sim::observation_to_values(o, v);
        for (std::size_t i = 0; i < sim::kObservationSize; ++i) d[sim::observation_field_names()[i]] = v[i];
        return d;
      }, "The values as {field: value}.")
      .def("__repr__", [](const boat::Observation& o) {
        return fmt::format("Observation(t_s={}, north_m={:.3f}, east_m={:.3f}, heading_rad={:.4f}, speed_over_ground_mps={:.3f})",
                           o.t_s, o.north_m, o.east_m, o.heading_rad, o.speed_over_ground_mps);
      });
  {
    py::list names;
    for (auto n : sim::observation_field_names()) names.append(n);
    m.attr("OBSERVATION_FIELDS") = py::tuple(names);
    py::list cols;
    for (auto n : kTrajectoryColumns) cols.append(n);
    m.attr("TRAJECTORY_COLUMNS") = py::tuple(cols);
  }

  py::class_<sim::Scenario>(m, "NativeScenario", "A loaded, validated scenario (use leeway.load_scenario).")
      .def_readonly("source", &sim::Scenario::source, "the file it came from, or built-in:NAME")
      .def_readonly("name", &sim::Scenario::name)
      .def_readonly("text", &sim::Scenario::text, "the scenario file's text")
      .def_readonly("overrides", &sim::Scenario::overrides, "the key=value overrides applied")
      .def_readonly("seed", &sim::Scenario::seed)
      .def_property_readonly("boat_kind", [](const sim::Scenario& s) { return s.boat.kind; })
      .def_property_readonly("controller_kind", &controller_kind)
      .def_property_readonly("duration_s", [](const sim::Scenario& s) { return s.run.duration_s; })
      .def_property_readonly("dt_s", [](const sim::Scenario& s) { return s.run.dt_s; })
      .def_property_readonly("control_dt_s", [](const sim::Scenario& s) { return s.run.control_dt_s; })
      .def_property_readonly("record_dt_s", [](const sim::Scenario& s) { return s.run.record_dt_s; })
      .def("__reduce__", [](const sim::Scenario& s) {
        // Built-in names and files load again; a scenario parsed from text is parsed again.
        return py::make_tuple(py::module_::import("leeway._rebuild").attr("scenario"), py::make_tuple(s.source, s.text, s.overrides));
      });
  m.def("_scenario_again", [](const std::string& source, const std::string& text, const std::vector<std::string>& o) {
    if (source.rfind("built-in:", 0) == 0) return io::load_scenario(source.substr(9), o);
    return io::parse_scenario(text, source, o);
  });

  m.def("_load", [](const std::string& path, const py::object& overrides) {
    return io::load_scenario(path, to_overrides(overrides));
  }, py::arg("path"), py::arg("overrides") = py::none());
  m.def("_parse", [](const std::string& text, const std::string& source, const py::object& overrides) {
    return io::parse_scenario(text, source, to_overrides(overrides));
  }, py::arg("text"), py::arg("source") = "<python>", py::arg("overrides") = py::none());
  m.def("builtin_scenarios", &io::builtin_scenarios, "Names of the built-in scenarios.");
  m.def("boat_models", [] { return sim::registry().boat_names(); }, "Names of the registered boat models.");
  m.def("controllers", [] { return sim::registry().controller_names(); }, "Names of the registered controllers.");
  m.def("_to_overrides", &to_overrides);

  py::class_<sim::Snapshot>(m, "Snapshot", "Everything that decides the rest of a run (Simulator.snapshot()); picklable.")
      .def_readonly("step", &sim::Snapshot::step, "the step index k (t = t0 + k dt)")
      .def_readonly("seed", &sim::Snapshot::seed)
      .def("__reduce__", [](const sim::Snapshot& s) {
        return py::make_tuple(py::module_::import("leeway._rebuild").attr("snapshot"), py::make_tuple(snapshot_state(s)));
      });
  m.def("_snapshot_from_state", &snapshot_from_state);

  py::class_<PySimulator>(m, "Simulator", R"doc(
One boat of a scenario, stepped from Python (the C++ stepping simulator underneath).

Simulator(scenario, overrides=None, controller=None)
    scenario:   a built-in name ("course_control", "position_keeping", ...), a scenario file path,
                or a leeway.Scenario.
    overrides:  {"dotted.key": value} applied on top of a name or file, with the scenario loader's
                own checks (e.g. {"wind.from_deg": 300, "run.duration_s": 60}); a bad key or value
                raises leeway.InputError (a ValueError) naming it and its allowed range.
    controller: None keeps the scenario's built-in controller; a callable obs -> (rudder, sail)
                (rad), or an object with update(obs, dt_s) (and optionally reset()), runs in the
                loop at the control period instead.

Time runs on t = t0 + k dt. step() and step(rudder=, sail=) advance one control period
(control_dt_s). Units: SI and radians everywhere (run() returns trajectory.csv's columns, whose
names carry their units, degrees included).
)doc")
      .def(py::init<const py::object&, const py::object&, const py::object&>(), py::arg("scenario") = "course_control",
           py::arg("overrides") = py::none(), py::arg("controller") = py::none())
      .def("reset", &PySimulator::reset, py::arg("seed") = py::none(), py::arg("state") = py::none(), R"doc(
reset(seed=None, state=None): back to the start (time t0, the controller's initial memory, the command at 0).
    seed:  int >= 0; draws the environment's random record (gusts) anew from it. None keeps the current one.
    state: the start state, a 1-D array in the order of state_fields (SI units, rad). None: the scenario's.
)doc")
      .def("step", &PySimulator::step, py::arg("rudder") = py::none(), py::arg("sail") = py::none(), R"doc(
step(rudder=None, sail=None) -> "running" | "finished" | "failed"
    One control period (control_dt_s). With no argument the controller (built-in or Python) decides;
    otherwise the setpoints rudder and sail (rad; rudder + turns to port, boom + to port) are held
    for the period (one not given keeps the one in force). NaN or infinite setpoints raise ValueError.
)doc")
      .def("advance_to", &PySimulator::advance_to, py::arg("t_s"),
           "advance_to(t_s): with the controller up to time t_s (s), capped at the run's end.")
      .def("run", &PySimulator::run, py::arg("record_dt_s") = py::none(), py::arg("forces") = false, R"doc(
run(record_dt_s=None, forces=False) -> leeway.Trajectory
    With the controller to the end of the run, from where the simulator is. Returns
    {column: NumPy array} with trajectory.csv's column names and units (t_s, north_m, heading_deg, ...),
    one row every record_dt_s seconds (default: the scenario's record period; a multiple of dt_s);
    with forces=True the force columns too (sail_surge_N, ...). .to_pandas() gives a DataFrame.
    A scenario with a [mission] is judged from where run() starts and, as in `leeway run`, ends on
    the control instant its task is done (mission.stop_when_done): the last row is that instant,
    and the simulator stays there (status "running"; run() again goes on from it).
)doc")
      .def("snapshot", [](const PySimulator& s) { return s.sim().snapshot(); },
           "snapshot() -> Snapshot: all that decides the rest of the run (a Python controller's own memory excepted).")
      .def("restore", [](PySimulator& s, const sim::Snapshot& snap) {
        // A snapshot from a pickle may be anything: a step outside the run would never finish.
        const auto& run = s.sim().settings();
        const long last = std::lround(run.duration_s / run.dt_s);
        if (snap.step < 0 || snap.step > last || snap.phase_done_step < -1 || snap.phase_done_step > last)
          throw py::value_error(fmt::format("restore: the snapshot's step {} is outside this run's [0, {}]", snap.step, last));
        for (double v : snap.state)
          if (!std::isfinite(v)) throw py::value_error("restore: the snapshot's state is not finite");
        s.sim().restore(snap);
      }, py::arg("snapshot"),
           "restore(snapshot): back to a snapshot of this simulator; the run continues with the same bytes.")
      .def("forces", [](const PySimulator& s) { return forces_to_python(s.sim().forces()); },
           "forces() -> {PART_DOF_UNIT: value}: the forces now, part by part in the body frame (N, N_m), as trajectory.csv's force columns.")
      .def("set_controller", &PySimulator::set_controller, py::arg("controller"),
           "set_controller(c): a Python controller (callable obs -> (rudder, sail) in rad), \"builtin\" for the scenario's, or None.")
      .def_property_readonly("controller", &PySimulator::controller)
      .def_property_readonly("observation", [](const PySimulator& s) { return s.sim().observation(); },
                             "What the sensors report now (leeway.Observation; SI units, rad).")
      .def_property_readonly("observation_array", [](const PySimulator& s) { return observation_array(s.sim().observation()); },
                             "The observation as a float64 array, order OBSERVATION_FIELDS.")
      .def_property_readonly("state", &PySimulator::state, "The boat's state now (float64 array, order state_fields; SI, rad).")
      .def_property_readonly("state_dict", &PySimulator::state_dict, "The state as {field: value}.")
      .def_property_readonly("state_fields", &PySimulator::state_fields, "Names (with units) of the state's entries.")
      .def_property_readonly("command", [](const PySimulator& s) { return s.sim().command(); }, "The setpoints in force (rad).")
      .def_property_readonly("time", [](const PySimulator& s) { return s.sim().time(); }, "t (s)")
      .def_property_readonly("step_index", [](const PySimulator& s) { return s.sim().step_index(); }, "k: t = t0 + k dt")
      .def_property_readonly("end_time", [](const PySimulator& s) { return s.sim().end_time(); }, "t0 + duration (s)")
      .def_property_readonly("status", [](const PySimulator& s) { return status_name(s.sim().status()); },
                             "\"running\", \"finished\" or \"failed\"")
      .def_property_readonly("done", [](const PySimulator& s) { return s.sim().done(); })
      .def_property_readonly("failure", [](const PySimulator& s) { return s.sim().failure(); }, "why the run failed")
      .def_property_readonly("failure_time", [](const PySimulator& s) { return s.sim().failure_time(); }, "when (s)")
      .def_property_readonly("seed", [](const PySimulator& s) { return s.sim().seed(); })
      .def_property_readonly("boat_kind", [](const PySimulator& s) { return s.sim().boat_kind(); })
      .def_property_readonly("dt_s", [](const PySimulator& s) { return s.sim().settings().dt_s; }, "integration step (s)")
      .def_property_readonly("control_dt_s", [](const PySimulator& s) { return s.sim().settings().control_dt_s; },
                             "control period: one step() (s)")
      .def_property_readonly("record_dt_s", [](const PySimulator& s) { return s.sim().settings().record_dt_s; })
      .def_property_readonly("scenario", [](const PySimulator& s) { return s.scenario(); }, "the NativeScenario it runs");

  py::class_<PyBatch>(m, "BatchSimulator", R"doc(
N independent boats of one scenario, all stepped in C++ by one call (arrays of shape (N, ...)).

BatchSimulator(scenario, overrides=None, n=None, seeds=None, initial_states=None,
               wind_speed_mps=None, wind_from_deg=None)
    scenario, overrides: as for leeway.Simulator.
    n:              number of boats (or give seeds).
    seeds:          N ints; default scenario seed + k for boat k.
    initial_states: (N, len(state_fields)) start states (SI, rad); default the scenario's start.
    wind_speed_mps: a number or N numbers: mean wind speed (NORSOK U_m10, or the scripted mean) (m/s).
    wind_from_deg:  a number or N numbers: where the mean wind comes from, clockwise from north (deg).
Boat k is bit for bit a leeway.Simulator of the scenario with boat k's seed, start and wind.
)doc")
      .def(py::init<const py::object&, const py::object&, std::optional<std::size_t>, const py::object&,
                    const py::object&, const py::object&, const py::object&>(),
           py::arg("scenario"), py::arg("overrides") = py::none(), py::arg("n") = py::none(),
           py::arg("seeds") = py::none(), py::arg("initial_states") = py::none(),
           py::arg("wind_speed_mps") = py::none(), py::arg("wind_from_deg") = py::none())
      .def("__len__", [](const PyBatch& b) { return b.batch().size(); })
      .def("step", &PyBatch::step, py::arg("commands") = py::none(), R"doc(
step(commands=None): one control period for every boat still running.
    commands: (N, 2) array of (rudder, sail) setpoints in rad; None uses the scenario's controller.
    Wrong shapes and non-finite values raise ValueError before any boat moves.
)doc")
      .def("reset", [](PyBatch& b) { b.batch().reset(); }, "Every boat back to its start.")
      .def("reset_boat", &PyBatch::reset_boat, py::arg("k"), py::arg("seed") = py::none(), py::arg("state") = py::none(),
           py::arg("wind_speed_mps") = py::none(), py::arg("wind_from_deg") = py::none(),
           "reset_boat(k, seed=None, state=None, wind_speed_mps=None, wind_from_deg=None): boat k anew.")
      .def("observations", &PyBatch::observations, py::arg("out") = py::none(),
           "observations(out=None) -> (N, 20) float64, columns OBSERVATION_FIELDS (SI, rad); fills `out` when given.")
      .def("states", &PyBatch::states, py::arg("out") = py::none(), "states(out=None) -> (N, len(state_fields)) float64.")
      .def("commands", &PyBatch::commands, "commands() -> (N, 2): the setpoints in force (rad).")
      .def("times", &PyBatch::times, "times() -> (N,): each boat's time (s).")
      .def("statuses", &PyBatch::statuses, "statuses() -> (N,) int8: 0 running, 1 finished, 2 failed.")
      .def("failure", [](const PyBatch& b, std::size_t k) {
        if (k >= b.batch().size()) throw py::index_error("failure: no such boat");
        return b.batch().boat(k).failure();
      }, py::arg("k"), "why boat k failed")
      .def("forces", [](const PyBatch& b, std::size_t k) {
        if (k >= b.batch().size()) throw py::index_error("forces: no such boat");
        return forces_to_python(b.batch().boat(k).forces());
      }, py::arg("k"), "boat k's forces now, as Simulator.forces()")
      .def("seeds", [](const PyBatch& b) {
        std::vector<std::uint64_t> s;
        for (std::size_t k = 0; k < b.batch().size(); ++k) s.push_back(b.batch().setup(k).seed);
        return s;
      })
      .def_property_readonly("all_done", [](const PyBatch& b) { return b.batch().all_done(); })
      .def_property_readonly("state_fields", [](const PyBatch& b) {
        std::vector<std::string> v;
        for (const auto& f : b.batch().state_fields()) v.emplace_back(f.name);
        return v;
      })
      .def_property_readonly("dt_s", [](const PyBatch& b) { return b.batch().settings().dt_s; })
      .def_property_readonly("control_dt_s", [](const PyBatch& b) { return b.batch().settings().control_dt_s; })
      .def_property_readonly("duration_s", [](const PyBatch& b) { return b.batch().settings().duration_s; })
      .def_property_readonly("has_controller", [](const PyBatch& b) { return b.batch().has_controller(); });

  m.def("_parse_axis", [](const std::string& text) {
    const auto a = study::parse_axis(text);
    return py::make_tuple(a.key, a.values);
  });
  // The header of sweep.csv for these axis keys.
  m.def("_sweep_header", [](const std::vector<std::string>& keys) {
    std::vector<study::SweepAxis> axes;
    for (const auto& k : keys) axes.push_back({k, {}});
    return sweep_lines(axes, {}).front();
  });
  // One combination of a sweep, run as `leeway sweep` runs it; its sweep.csv line.
  m.def("_sweep_row", [](const std::string& scenario, const std::vector<std::string>& base,
                         const std::vector<std::string>& keys, const std::vector<std::string>& values) {
    if (keys.size() != values.size()) throw py::value_error("_sweep_row: one value per key");
    std::vector<study::SweepAxis> axes;
    for (std::size_t i = 0; i < keys.size(); ++i) axes.push_back({keys[i], {values[i]}});
    std::vector<std::string> rows;
    {
      py::gil_scoped_release nogil;
      const auto runs = study::run_sweep(scenario, base, axes, 1);
      rows = sweep_lines(axes, runs);
    }
    if (rows.size() != 2) throw std::runtime_error("_sweep_row: expected one row");
    return rows[1];
  });

  py::class_<PyReferee>(m, "Referee", R"doc(
The judge of a scenario's [mission] (fleet race, upwind beat, WRSC station keeping, area scanning,
route): the referee `leeway run` uses, fed with observations from Python.

Referee(scenario, overrides=None)   # as Simulator(...); ValueError if it has no [mission]
    ref.add(sim.observation)        # each observation in time order (e.g. after every step)
    ref.score()                     # dict: summary.json's "mission" block (task, completed, ...)
    ref.done                        # the task is over (leeway run stops there)
    ref.mission                     # the mission's geometry (north/east, m) for a controller
)doc")
      .def(py::init<const py::object&, const py::object&>(), py::arg("scenario"), py::arg("overrides") = py::none())
      .def("add", &PyReferee::add, py::arg("observation"),
           "add(observation): the next observation (leeway.Observation), later than the last one.")
      .def("score", &PyReferee::score, "score() -> dict: the score of the observations so far, as summary.json's \"mission\".")
      .def("describe", &PyReferee::describe, "describe() -> str: the score in one line, as `leeway run` prints it.")
      .def("__str__", &PyReferee::describe)
      .def_property_readonly("done", &PyReferee::done, "True once the task is over (every leg, the window, every cell).")
      .def_property_readonly("mission", &PyReferee::mission,
                             "The mission as loaded: task, legs (waypoint/mark/line, north/east in m), station, area, ...");

  // pybind11 2.10 aborts the interpreter on the default protocol-0/1 reduction of its objects
  // (copyreg._reduce_ex: pickle.dumps(obj, 0), obj.__reduce__()): the classes above define their
  // own __reduce__; these three cannot be pickled and say so.
  const std::pair<const char*, const char*> unpicklable[] = {
      {"Simulator", "it holds a running simulation (pickle a snapshot())"},
      {"BatchSimulator", "it holds a running simulation (pickle a snapshot())"},
      {"Referee", "it holds a run's judging so far (pickle its score())"}};
  for (const auto& [name, why] : unpicklable) {
    py::object cls = m.attr(name);
    cls.attr("__reduce__") = py::cpp_function(
        [name = std::string(name), why = std::string(why)](const py::object&) -> py::object {
          throw py::type_error(fmt::format("cannot pickle leeway.{}: {}", name, why));
        },
        py::is_method(cls), py::name("__reduce__"));
  }
}
