#include "solver/util/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace strad {

void parallelForChunks(size_t n, size_t grain,
                       const std::function<void(size_t begin, size_t end)>& body) {
  if (n == 0) return;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain == 0 ? 1 : grain),
                    [&](const tbb::blocked_range<size_t>& r) { body(r.begin(), r.end()); });
}

int workerIndex() {
  const int index = tbb::this_task_arena::current_thread_index();
  return index < 0 ? 0 : index;
}

int workerSlots() {
  return tbb::this_task_arena::max_concurrency();
}

int workerThreads() {
  const size_t allowed =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return int(std::min<size_t>(allowed, size_t(workerSlots())));
}

struct ThreadLimit::Impl {
  tbb::global_control control;
};

ThreadLimit::ThreadLimit(int threads)
    : impl_(
          new Impl{tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                       threads > 0 ? threads : tbb::info::default_concurrency())}) {
}

ThreadLimit::~ThreadLimit() = default;

}  // namespace strad
