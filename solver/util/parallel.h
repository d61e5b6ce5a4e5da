// Data-parallel loops on TBB's worker threads, behind a small interface so that only this file's
// implementation depends on TBB. Every loop here writes state owned by its indices, so results
// never depend on the number of threads.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace strad {

// Calls body(begin, end) on disjoint chunks of [0, n) (of about `grain` indices), in parallel.
void parallelForChunks(size_t n, size_t grain,
                       const std::function<void(size_t begin, size_t end)>& body);

// Calls body(i) for every i in [0, n), in parallel.
template <typename Body>
void parallelFor(size_t n, const Body& body, size_t grain = 64) {
  parallelForChunks(n, grain, [&](size_t begin, size_t end) {
    for (size_t i = begin; i != end; ++i) body(i);
  });
}

// The index of the calling worker thread in [0, workerSlots()): lets a loop keep per-thread
// accumulators without locks.
int workerIndex();
int workerSlots();

// The worker threads a parallel loop may run on now: the ThreadLimit's count, at most the
// slots of the calling thread's arena.
int workerThreads();

// Caps the worker threads for its lifetime: `threads` of them, or all cores for 0.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strad
