#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace placegrasp {

/// Reports `done` units of work out of `total` (any unit), from any thread.
using ProgressCallback = std::function<void(long done, long total)>;

/// A progress bar on stderr with rate and ETA, drawn only when stderr is a terminal and the
/// bar is enabled (--quiet turns it off), at most ten times a second. Thread-safe.
class ProgressBar {
 public:
  /// `total` may be 0 when it is only known later (Update sets it).
  ProgressBar(std::string label, long total, bool enabled = true);
  ~ProgressBar();  ///< ends the line if one was drawn
  void Advance(long steps = 1);
  /// Sets the work done and the total, as a ProgressCallback does.
  void Update(long done, long total);
  /// A callback that updates this bar (which must outlive it).
  ProgressCallback Callback();
  /// Prints one line to stdout above the bar (printf format), so that messages and the bar do
  /// not run into each other.
  void Print(const char* format, ...) __attribute__((format(printf, 2, 3)));

 private:
  void DrawLocked(bool final);

  std::string label_;
  long total_, done_ = 0;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace placegrasp
