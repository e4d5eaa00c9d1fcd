#pragma once

#include <stdexcept>
#include <string>

namespace placegrasp {

/// One value of an enum and the name files, flags and messages use for it.
template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

/// Each enum's names live in one table, `const EnumName<E> kENames[] = {...}`; these read it,
/// so the name of a value, the value of a name and the list of names in a message cannot drift.

/// The name of `value` ("?" if the table misses it, which a test of each table rules out).
template <typename Enum, size_t N>
const char* NameOf(const EnumName<Enum> (&table)[N], Enum value) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

/// "a, b or c": every name of the table, in its order.
template <typename Enum, size_t N>
std::string NameList(const EnumName<Enum> (&table)[N]) {
  std::string list;
  for (size_t i = 0; i < N; ++i) {
    list += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
  }
  return list;
}

/// The value called `name`.
/// @throws std::invalid_argument "unknown WHAT 'NAME'; use a, b or c".
template <typename Enum, size_t N>
Enum ValueOf(const EnumName<Enum> (&table)[N], const std::string& name, const std::string& what) {
  for (const EnumName<Enum>& entry : table) {
    if (name == entry.name) return entry.value;
  }
  throw std::invalid_argument("unknown " + what + " '" + name + "'; use " + NameList(table));
}

}  // namespace placegrasp
