#include "leeway/sim/registry.hpp"

#include <algorithm>

#include "leeway/core/error.hpp"

namespace leeway::sim {

namespace {
template <class E>
void add_or_replace(std::vector<E>& entries, E entry) {
  auto it = std::find_if(entries.begin(), entries.end(), [&](const E& e) { return e.name == entry.name; });
  if (it != entries.end()) *it = std::move(entry);
  else entries.push_back(std::move(entry));
}

template <class E>
const E* find(const std::vector<E>& entries, const std::string& name) {
  auto it = std::find_if(entries.begin(), entries.end(), [&](const E& e) { return e.name == name; });
  return it == entries.end() ? nullptr : &*it;
}

template <class E>
std::vector<std::string> names(const std::vector<E>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.name);
  return out;
}
}  // namespace

void Registry::add(BoatEntry entry) { add_or_replace(boats_, std::move(entry)); }
void Registry::add(ControllerEntry entry) { add_or_replace(controllers_, std::move(entry)); }
const BoatEntry* Registry::boat(const std::string& name) const { return find(boats_, name); }
const ControllerEntry* Registry::controller(const std::string& name) const { return find(controllers_, name); }
std::vector<std::string> Registry::boat_names() const { return names(boats_); }
std::vector<std::string> Registry::controller_names() const { return names(controllers_); }

namespace {
std::unique_ptr<Simulator> make(const Scenario& sc, const Simulator* model_of) {
  const BoatEntry* boat = registry().boat(sc.boat.kind);
  if (!boat) throw core::InputError("boat.model = \"" + sc.boat.kind + "\" is not a registered boat");
  std::unique_ptr<control::ControllerBase> controller;
  if (!sc.controller.kind.empty()) {
    const ControllerEntry* c = registry().controller(sc.controller.kind);
    if (!c) throw core::InputError("controller.type = \"" + sc.controller.kind + "\" is not a registered controller");
    if (c->needs_mission && sc.mission.task == mission::Task::kNone)
      throw core::InputError("controller.type = \"" + sc.controller.kind + "\" sails a mission: the scenario needs a [mission] section");
    controller = c->make(sc.controller);
    if (sc.mission.task != mission::Task::kNone) controller->set_mission(sc.mission);
  }
  return boat->make(sc, std::move(controller), model_of);
}
}  // namespace

std::unique_ptr<Simulator> make_simulator(const Scenario& sc) { return make(sc, nullptr); }
std::unique_ptr<Simulator> make_simulator(const Scenario& sc, const Simulator& model_of) { return make(sc, &model_of); }

}  // namespace leeway::sim
