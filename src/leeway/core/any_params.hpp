#pragma once
// The parameters of a boat or a controller chosen by name in a scenario: the name the scenario
// uses and the concrete Params struct of that kind, held without the holder knowing its type.

#include <any>
#include <stdexcept>
#include <string>

namespace leeway::core {

struct AnyParams {
  std::string kind;  // the registered name: "wille4dof", "course_control", ...
  std::any value;    // the kind's Params struct

  template <class P> bool holds() const { return std::any_cast<P>(&value) != nullptr; }
  template <class P> const P* get_if() const { return std::any_cast<P>(&value); }
  template <class P> P* get_if() { return std::any_cast<P>(&value); }
  // The Params of type P; throws std::logic_error naming the kind when it holds another type.
  template <class P> const P& get() const {
    if (const P* p = get_if<P>()) return *p;
    throw std::logic_error("parameters of \"" + kind + "\" are not of the type asked for");
  }
  template <class P> P& get() { return const_cast<P&>(static_cast<const AnyParams&>(*this).get<P>()); }
};

}  // namespace leeway::core
