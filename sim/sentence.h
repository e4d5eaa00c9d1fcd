#pragma once

#include <cstdio>
#include <string>

namespace placegrasp {

/// A trial's reason with up to two numbers in it, printf-style ("slip: %.1f mm, %.2f rad").
inline std::string Sentence(const char* format, double a, double b = 0) {
  char text[200];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

}  // namespace placegrasp
