#pragma once

#include <stdexcept>
#include <string>

#include "core/util/enum_names.h"

namespace placegrasp {

/// An option out of range, naming its field: what() is "FIELD PROBLEM" (e.g. "d_safe must be a
/// non-negative length in metres, got -1"). Options structs throw it from Validate(); a front
/// end words the field as its own name for it: the command line as its flag (--d-safe), Python
/// as its keyword (d_safe), a scene file as its key.
class InvalidField : public std::invalid_argument {
 public:
  InvalidField(const std::string& field, const std::string& problem)
      : std::invalid_argument(field + " " + problem), field_(field), problem_(problem) {}
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string field_, problem_;
};

/// The value of the option `field` called `name`, from the enum's name table.
/// @throws InvalidField(field, "'NAME' is unknown; use a, b or c").
template <typename Enum, size_t N>
Enum FieldValue(const EnumName<Enum> (&table)[N], const std::string& name,
                const std::string& field) {
  if (const auto value = FindValue(table, name)) return *value;
  throw InvalidField(field, "'" + name + "' is unknown; use " + NameList(table));
}

/// Throws InvalidField(field, "must be positive, got V") unless `value` is positive and finite.
void RequirePositive(double value, const std::string& field);

/// Throws InvalidField(field, "must be a non-negative length in metres[ (or infinity)], got V")
/// unless `value` ≥ 0 and finite (or +∞ when `infinity_allowed`).
void RequireNonNegativeLength(double value, const std::string& field,
                              bool infinity_allowed = false);

/// The number as the messages print it: shortest form that reads back the same ("0.005", "-1").
std::string FormatNumber(double value);

}  // namespace placegrasp
