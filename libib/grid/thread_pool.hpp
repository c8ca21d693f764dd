#pragma once
// A tiny fork-join pool of std::threads for the solver's parallel loops. Workers sleep on a
// condition variable between jobs (no spinning: the machines this runs on are shared, and
// spinning barriers made 2-thread OpenMP runs 3-100x slower there, TOOLCHAIN.md).
// threads = 1 runs everything on the calling thread with no synchronisation at all.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace ib {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // total threads including the caller, >= 1
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return threads_; }

  // Calls body(task) for task = 0..tasks-1, tasks handed out dynamically to the threads;
  // returns when all are done.
  template <class F>
  void run_tasks(int tasks, F&& body) {
    if (threads_ == 1 || tasks <= 1) {
      for (int t = 0; t < tasks; ++t) body(t);
      return;
    }
    using Body = std::remove_reference_t<F>;
    dispatch(tasks, [](void* ctx, int task) { (*static_cast<Body*>(ctx))(task); },
             const_cast<void*>(static_cast<const void*>(&body)));
  }

  // Splits [0, n) into size() contiguous chunks and calls body(begin, end, chunk).
  template <class F>
  void parallel_for(std::int64_t n, F&& body) {
    const int chunks = threads_;
    run_tasks(chunks, [&](int c) { body(n * c / chunks, n * (c + 1) / chunks, c); });
  }

 private:
  using TaskFn = void (*)(void*, int);
  void dispatch(int tasks, TaskFn fn, void* ctx);
  void worker_loop();
  void drain();

  int threads_ = 1;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  std::uint64_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  TaskFn fn_ = nullptr;
  void* ctx_ = nullptr;
  int tasks_ = 0;
  std::atomic<int> next_task_{0};
};

}  // namespace ib
