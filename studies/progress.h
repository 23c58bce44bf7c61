// Progress of a long run on stderr, only when stderr is a terminal (not in logs, pipes or CI):
// "grid: 1234/26368 (4%)", updated in place at most every percent.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <string>

namespace throwcam {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet)
      : label_(std::move(label)), total_(total), enabled_(!quiet && total > 0 && isatty(2)) {}
  ~Progress() {
    if (enabled_ && shown_ >= 0) std::fprintf(stderr, "\r%*s\r", 60, "");
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-safe.
  void Tick() {
    if (!enabled_) return;
    const long done = ++done_;
    const long percent = 100 * done / total_;
    long shown = shown_.load();
    if (percent > shown && shown_.compare_exchange_strong(shown, percent)) {
      std::fprintf(stderr, "\r%s: %ld/%ld (%ld%%)", label_.c_str(), done, total_, percent);
      std::fflush(stderr);
    }
  }

 private:
  std::string label_;
  long total_;
  bool enabled_;
  std::atomic<long> done_{0};
  std::atomic<long> shown_{-1};
};

}  // namespace throwcam
