#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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

/// "a, b or c": the names in their order, for messages that list the choices.
inline std::string JoinAlternatives(const std::vector<std::string>& names) {
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return list;
}

/// Every name of the table, in its order.
template <typename Enum, size_t N>
std::vector<std::string> NamesOf(const EnumName<Enum> (&table)[N]) {
  std::vector<std::string> names;
  for (const EnumName<Enum>& entry : table) names.push_back(entry.name);
  return names;
}

/// "a, b or c": every name of the table, in its order.
template <typename Enum, size_t N>
std::string NameList(const EnumName<Enum> (&table)[N]) {
  return JoinAlternatives(NamesOf(table));
}

/// The value called `name`, or none when the table has no such name.
template <typename Enum, size_t N>
std::optional<Enum> FindValue(const EnumName<Enum> (&table)[N], const std::string& name) {
  for (const EnumName<Enum>& entry : table) {
    if (name == entry.name) return entry.value;
  }
  return std::nullopt;
}

/// The value called `name`.
/// @throws std::invalid_argument "unknown WHAT 'NAME'; use a, b or c".
template <typename Enum, size_t N>
Enum ValueOf(const EnumName<Enum> (&table)[N], const std::string& name, const std::string& what) {
  if (const auto value = FindValue(table, name)) return *value;
  throw std::invalid_argument("unknown " + what + " '" + name + "'; use " + NameList(table));
}

}  // namespace placegrasp
