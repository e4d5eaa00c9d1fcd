#pragma once

#include <algorithm>

namespace placegrasp {

/// Whether a body keeps more than `gap` from the environment over a straight translation
/// s ∈ [0, length], by sphere tracing with exact distances: `distance(s)` is the body's distance
/// at s, and where it is d > gap no pose within d − gap of the current one (a pure translation)
/// can come within gap, so the next pose checked is max(d − gap, step) farther. Certified
/// between poses wherever the body keeps more than gap + step away; `step` bounds the gaps
/// elsewhere.
template <typename Distance>
bool StraightMotionKeeps(double length, double step, double gap, const Distance& distance) {
  for (double s = 0;;) {
    const double d = distance(s);
    if (!(d > gap)) return false;
    if (s >= length) return true;
    s = std::min(length, s + std::max(d - gap, step));
  }
}

}  // namespace placegrasp
