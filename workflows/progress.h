// How a long workflow reports how far it is: a callback the caller gives (the app draws it on
// the terminal; a Python caller may log it). Workflows never print.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <string_view>
#include <utility>

namespace throwcam {

struct ProgressUpdate {
  std::string_view task;  // "observe", "grid", "dataset" ...
  long done = 0;
  long total = 0;
};
// May be called from any worker thread, concurrently: it must be thread-safe.
using ProgressFn = std::function<void(const ProgressUpdate&)>;

// Counts finished items of one task and reports each to a ProgressFn (none: counts only).
class ProgressCounter {
 public:
  ProgressCounter(ProgressFn fn, std::string task, long total)
      : fn_(std::move(fn)), task_(std::move(task)), total_(total) {}
  void Tick() {
    const long done = ++done_;
    if (fn_) fn_({task_, done, total_});
  }
  long done() const { return done_.load(); }

 private:
  ProgressFn fn_;
  std::string task_;
  long total_;
  std::atomic<long> done_{0};
};

}  // namespace throwcam
