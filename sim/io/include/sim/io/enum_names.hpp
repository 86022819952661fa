#pragma once
/// @file enum_names.hpp
/// The one way an enum meets its names in files: a table of (value, name) pairs, looked up in
/// both directions.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace sim {

template <class E>
using EnumName = std::pair<E, const char*>;

/// The name of `e` in `table`, or "?" if it has none.
template <class E, std::size_t N>
const char* enum_name(const EnumName<E> (&table)[N], E e) {
  for (const auto& [value, name] : table) {
    if (value == e) return name;
  }
  return "?";
}

/// The value named `s` in `table`, or nothing.
template <class E, std::size_t N>
std::optional<E> enum_value(const EnumName<E> (&table)[N], const std::string& s) {
  for (const auto& [value, name] : table) {
    if (s == name) return value;
  }
  return std::nullopt;
}

/// "a, b or c": the names of `table`, for error messages.
template <class E, std::size_t N>
std::string enum_names(const EnumName<E> (&table)[N]) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    out += (i == 0 ? "" : i + 1 == N ? " or " : ", ");
    out += table[i].second;
  }
  return out;
}

}  // namespace sim
