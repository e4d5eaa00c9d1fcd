#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace placegrasp {

/// A progress bar on stderr with rate and ETA, drawn only when stderr is a terminal and the
/// bar is enabled (--quiet turns it off), at most ten times a second. Thread-safe.
class ProgressBar {
 public:
  ProgressBar(std::string label, long total, bool enabled = true);
  ~ProgressBar();  ///< ends the line if one was drawn
  void Advance(long steps = 1);

 private:
  void Draw(bool final);

  std::string label_;
  long total_, done_ = 0;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace placegrasp
