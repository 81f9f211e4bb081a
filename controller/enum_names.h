// Enum names, declared once beside each enum as a table of {value, name}:
// ToString, the scenario schema's choices and every reader of a written name
// use the same table.
#pragma once

#include <cstddef>
#include <cstring>
#include <optional>

namespace vfsim {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

// v's name in its table; "?" if the table lacks it (a broken invariant).
template <typename E, std::size_t N>
constexpr const char* NameIn(const EnumName<E> (&table)[N], E v) {
  for (const EnumName<E>& e : table)
    if (e.value == v) return e.name;
  return "?";
}

// The value a name stands for in the table, if any.
template <typename E, std::size_t N>
std::optional<E> ValueIn(const EnumName<E> (&table)[N], const char* name) {
  for (const EnumName<E>& e : table)
    if (std::strcmp(e.name, name) == 0) return e.value;
  return std::nullopt;
}

}  // namespace vfsim

// An enum's table of names and its ToString, declared together:
//   enum class Side { kOut, kIn };
//   VFSIM_ENUM_NAMES(Side, kSideNames, {Side::kOut, "keep_out"}, {Side::kIn, "keep_in"})
// (inside namespace vfsim). The table serves ToString, the schema's choices
// and every reader of a written name.
#define VFSIM_ENUM_NAMES(Enum, table, ...)                            \
  inline constexpr EnumName<Enum> table[] = {__VA_ARGS__};            \
  inline const char* ToString(Enum v) { return NameIn(table, v); }
