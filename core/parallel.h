// Work over items on several threads with results that do not depend on the thread count.
//   ParallelFor(count, threads, fn): fn(item, worker) for every item; results must be stored
//     by item (not by worker). The first exception thrown by any item is rethrown here.
//   ParallelOrdered(count, threads, window, produce, consume): produce(item, worker) -> T runs
//     on the workers, consume(item, T&&) on the calling thread in item order, with at most
//     `window` produced items waiting: long runs stream in bounded memory.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace throwcam {

inline int DefaultThreads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

template <class Fn>
void ParallelFor(int count, int threads, Fn&& fn) {
  threads = std::clamp(threads, 1, std::max(1, count));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int worker) {
    for (;;) {
      const int item = next.fetch_add(1);
      if (item >= count) return;
      try {
        fn(item, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(count);
        return;
      }
    }
  };
  if (threads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(threads));
    for (int w = 0; w < threads; ++w) pool.emplace_back(work, w);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

template <class Produce, class Consume>
void ParallelOrdered(int count, int threads, int window, Produce&& produce, Consume&& consume) {
  using T = decltype(produce(0, 0));
  threads = std::clamp(threads, 1, std::max(1, count));
  if (threads == 1) {
    for (int item = 0; item < count; ++item) consume(item, produce(item, 0));
    return;
  }
  window = std::max(window, threads);
  std::vector<std::optional<T>> slots(static_cast<size_t>(window));
  std::mutex mutex;
  std::condition_variable changed;
  int next_item = 0;      // next item a worker takes
  int next_consumed = 0;  // next item the caller consumes
  bool stop = false;
  std::exception_ptr error;
  auto work = [&](int worker) {
    for (;;) {
      int item = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return stop || next_item < next_consumed + window; });
        if (stop || next_item >= count) return;
        item = next_item++;
      }
      try {
        T value = produce(item, worker);
        const std::lock_guard<std::mutex> lock(mutex);
        slots[static_cast<size_t>(item % window)] = std::move(value);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads));
  for (int w = 0; w < threads; ++w) pool.emplace_back(work, w);
  try {
    for (int item = 0; item < count; ++item) {
      std::optional<T> value;
      {
        std::unique_lock<std::mutex> lock(mutex);
        auto& slot = slots[static_cast<size_t>(item % window)];
        changed.wait(lock, [&] { return stop || slot.has_value(); });
        if (!slot.has_value()) break;  // stopped by an error
        value = std::move(slot);
        slot.reset();
        ++next_consumed;
      }
      changed.notify_all();
      consume(item, std::move(*value));
    }
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::current_exception();
    stop = true;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  changed.notify_all();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace throwcam
