#include "core/util/invalid_field.h"

#include <cmath>
#include <sstream>

namespace placegrasp {

std::string FormatNumber(double value) {
  std::ostringstream s;
  s.precision(15);
  s << value;
  return s.str();
}

void RequireNonNegativeLength(double value, const std::string& field, bool infinity_allowed) {
  if (!(value >= 0) || (!infinity_allowed && !std::isfinite(value))) {
    throw InvalidField(field, std::string("must be a non-negative length in metres") +
                                  (infinity_allowed ? " (or infinity)" : "") + ", got " +
                                  FormatNumber(value));
  }
}

void RequirePositive(double value, const std::string& field) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw InvalidField(field, "must be positive, got " + FormatNumber(value));
  }
}

}  // namespace placegrasp
