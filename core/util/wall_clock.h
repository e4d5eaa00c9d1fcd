#pragma once

#include <chrono>
#include <ctime>
#include <string>

namespace placegrasp {

/// Wall-clock seconds since `start` (for the timings that results report).
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The current UTC time as ISO 8601, for manifests.
inline std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

}  // namespace placegrasp
