#pragma once

#include <chrono>

namespace placegrasp {

/// Wall-clock seconds since `start` (for the timings that results report).
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace placegrasp
