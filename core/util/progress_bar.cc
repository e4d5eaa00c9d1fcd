#include "core/util/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace placegrasp {
namespace {

// 950, 12.3k, 95.4M: counts and rates short enough for one terminal line.
std::string Compact(double value) {
  char text[32];
  if (value < 1e4) {
    std::snprintf(text, sizeof text, value < 100 ? "%.3g" : "%.0f", value);
  } else if (value < 1e6) {
    std::snprintf(text, sizeof text, "%.1fk", value / 1e3);
  } else {
    std::snprintf(text, sizeof text, "%.1fM", value / 1e6);
  }
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, long total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) DrawLocked(true);
}

void ProgressBar::Advance(long steps) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += steps;
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  DrawLocked(false);
}

void ProgressBar::Update(long done, long total) {
  if (!enabled_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    total_ = total;
    done_ = std::max(done_, done);  // reports from threads may arrive out of order
  }
  Advance(0);
}

ProgressCallback ProgressBar::Callback() {
  return [this](long done, long total) { Update(done, total); };
}

void ProgressBar::Print(const char* format, ...) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  va_list arguments;
  va_start(arguments, format);
  std::vfprintf(stdout, format, arguments);
  va_end(arguments);
  std::fflush(stdout);
  if (drawn_) DrawLocked(false);
}

void ProgressBar::DrawLocked(bool final) {
  if (total_ <= 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done_ / elapsed : 0;
  // Before 1 % of the work the rate says little about the rest.
  char eta[32] = "?";
  if (rate > 0 && 100 * done_ >= total_) {
    std::snprintf(eta, sizeof eta, "%.0f s", (total_ - done_) / rate);
  }
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * std::min(done_, total_) / total_);
  std::fprintf(stderr, "\r\033[K%s [%s%s] %s/%s %s/s ETA %s", label_.c_str(),
               std::string(filled, '#').c_str(), std::string(kWidth - filled, ' ').c_str(),
               Compact(done_).c_str(), Compact(total_).c_str(), Compact(rate).c_str(), eta);
  if (final) std::fputc('\n', stderr);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace placegrasp
