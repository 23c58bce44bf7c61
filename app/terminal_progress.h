// Progress of a long run on stderr, only when stderr is a terminal (never in logs, pipes, CI
// or output files): "grid: 1234/26368 (4%), 12 s left", redrawn in place at most once a
// percent. Fed by the workflows' ProgressFn from any thread.
#pragma once

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

#include "workflows/progress.h"

namespace throwcam {

class TerminalProgress {
 public:
  explicit TerminalProgress(bool quiet) : enabled_(!quiet && isatty(2)) {}
  ~TerminalProgress() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 72, "");
  }
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  ProgressFn Fn() {
    if (!enabled_) return {};
    return [this](const ProgressUpdate& u) { Show(u); };
  }

 private:
  void Show(const ProgressUpdate& u) {
    if (u.total <= 0) return;
    const long percent = 100 * u.done / u.total;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (std::string(u.task) != task_) {
      task_ = std::string(u.task);
      start_ = std::chrono::steady_clock::now();
      percent_ = -1;
    }
    if (percent <= percent_) return;
    percent_ = percent;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    char eta[48] = "";
    if (u.done > 0 && u.done < u.total && elapsed > 1.0) {
      std::snprintf(eta, sizeof(eta), ", %.0f s left",
                    elapsed * static_cast<double>(u.total - u.done) / static_cast<double>(u.done));
    }
    std::fprintf(stderr, "\r%s: %ld/%ld (%ld%%)%s   ", task_.c_str(), u.done, u.total, percent,
                 eta);
    std::fflush(stderr);
    shown_ = true;
  }

  bool enabled_;
  std::mutex mutex_;
  std::string task_;
  std::chrono::steady_clock::time_point start_;
  long percent_ = -1;
  bool shown_ = false;
};

}  // namespace throwcam
