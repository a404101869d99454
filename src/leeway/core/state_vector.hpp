#pragma once
// Arithmetic on state structs made only of doubles, so that boats keep named fields (u, v, p, r)
// while the integrator treats their state as a vector.

#include <array>
#include <bit>
#include <cmath>
#include <algorithm>
#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>

namespace leeway::core {

namespace detail {
// True when S can be brace-initialised from N doubles without narrowing: with N = sizeof(S) / 8
// that rules out members of any other arithmetic type (a float or int member would narrow).
template <class S, std::size_t... I>
constexpr bool braces_from_doubles(std::index_sequence<I...>) {
  // `d` is not a constant expression, so double -> float counts as narrowing.
  return requires(double d) { S{(static_cast<void>(I), d)...}; };
}
}  // namespace detail

// A struct whose every member is a double: trivially copyable, a whole number of doubles, and
// brace-initialisable from that many doubles.
template <class S>
concept DoubleStruct = std::is_trivially_copyable_v<S> && std::is_standard_layout_v<S> &&
                       std::is_aggregate_v<S> && sizeof(S) % sizeof(double) == 0 &&
                       alignof(S) == alignof(double) &&
                       detail::braces_from_doubles<S>(std::make_index_sequence<sizeof(S) / sizeof(double)>{});

template <DoubleStruct S>
using AsArray = std::array<double, sizeof(S) / sizeof(double)>;

template <DoubleStruct S>
AsArray<S> to_array(const S& s) { return std::bit_cast<AsArray<S>>(s); }

template <DoubleStruct S>
S from_array(const AsArray<S>& a) { return std::bit_cast<S>(a); }

// The struct from its values in member order; `v` must hold exactly that many.
template <DoubleStruct S>
S from_values(std::span<const double> v) {
  AsArray<S> a{};
  std::copy(v.begin(), v.end(), a.begin());
  return from_array<S>(a);
}

// y + a * x, element by element.
template <DoubleStruct S>
S axpy(double a, const S& x, const S& y) {
  auto xa = to_array(x);
  auto ya = to_array(y);
  for (std::size_t i = 0; i < xa.size(); ++i) ya[i] += a * xa[i];
  return from_array<S>(ya);
}

// True when every element is finite.
template <DoubleStruct S>
bool all_finite(const S& s) {
  for (double x : to_array(s))
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace leeway::core
