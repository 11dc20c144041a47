#include "orchestration/process/progress.h"

#include <unistd.h>

#include <cstdio>

namespace tcap {

ProgressBar::ProgressBar(std::string label, int total, double log_interval_s)
    : label_(std::move(label)), total_(total), terminal_(isatty(STDERR_FILENO) != 0), log_interval_s_(log_interval_s),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(int done) {
  if (finished_ || (!terminal_ && log_interval_s_ <= 0)) return;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::duration<double>(0.1) : std::chrono::duration<double>(log_interval_s_);
  if (done < total_ && now - last_draw_ < interval) return;
  if (!terminal_ && done >= total_) return;  // the caller's summary line says the end
  last_draw_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0;
  const double ms = done > 0 ? 1000 * seconds / done : 0.0;
  if (!terminal_) {
    std::fprintf(stderr, "%s: %d/%d  %.1f ms/frame  %.2f frames/s  ETA %.0f s\n", label_.c_str(), done, total_, ms, rate,
                 eta);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
  std::fprintf(stderr, "\r%s [%s%s] %d/%d  %.1f ms/frame  %.2f frames/s  ETA %.0f s\033[K", label_.c_str(),
               std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done, total_, ms, rate,
               eta);
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!terminal_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

}  // namespace tcap
