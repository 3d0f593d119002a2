// silclip — the one parallel loop (see parallel_for.h).
#include "geom/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace silclip {

namespace {

unsigned machine_cores() {
  static const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return cores;
}

}  // namespace

unsigned parallel_workers(std::size_t n, const ParallelOptions& options) {
  const std::size_t chunk = std::max<std::size_t>(1, options.chunk);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  const std::size_t per_worker = std::max<std::size_t>(1, options.min_per_worker);
  std::size_t workers = options.threads ? std::min(options.threads, machine_cores()) : machine_cores();
  workers = std::min({workers, chunks, n / per_worker});
  return static_cast<unsigned>(std::max<std::size_t>(1, workers));
}

namespace detail {

void run_parallel_chunks(std::size_t n, const ParallelOptions& options, ChunkFunction call,
                         void* context) {
  if (n == 0) return;
  const std::size_t chunk = std::max<std::size_t>(1, options.chunk);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  const unsigned workers = parallel_workers(n, options);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::atomic<bool> cancelled{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::size_t failed_chunk = chunks;
  auto work = [&](unsigned worker) {
    for (;;) {
      if (stop.load(std::memory_order_relaxed)) return;
      const std::size_t c = next.fetch_add(1, std::memory_order_relaxed);
      if (c >= chunks) return;
      if (cancel_requested(options.cancel)) {  // chunk c will not run
        cancelled.store(true, std::memory_order_relaxed);
        stop.store(true, std::memory_order_relaxed);
        return;
      }
      try {
        call(context, c * chunk, std::min(n, (c + 1) * chunk), worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (c < failed_chunk) {
          failed_chunk = c;
          failure = std::current_exception();
        }
        stop.store(true, std::memory_order_relaxed);
        return;
      }
    }
  };
  if (workers <= 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    try {
      for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work, t);
    } catch (...) {  // a thread could not be started: the ones running (and this one) do the rest
    }
    work(0);
    for (std::thread& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (cancelled.load()) throw Cancelled();
}

}  // namespace detail

}  // namespace silclip
