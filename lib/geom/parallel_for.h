// silclip — the one parallel loop of the library.
//
// What: body(begin, end, worker) over [0, n) cut into chunks of `chunk` consecutive indices;
// the workers (the calling thread is worker 0) take chunks from a shared counter in increasing
// order, so uneven chunks balance and the chunks taken at any moment form a prefix of [0, n).
// Results written per index do not depend on the thread count or on scheduling.
//
// Workers: options.threads, 0 meaning all cores; never more than the machine's cores
// (std::thread::hardware_concurrency), never more than one per `min_per_worker` indices, at
// least one. threads = 1 (or a single chunk) runs on the calling thread alone, with no thread
// started.
//
// Cancellation (core/cancellation.h): `cancel` is polled before every chunk; once it is seen
// set no further chunk starts, and the call throws Cancelled after every worker has stopped.
// A loop that finished every chunk before the flag was set returns normally.
//
// Exceptions: when body throws, no further chunk starts, every worker is joined, and the call
// rethrows the exception of the lowest chunk that threw — the one a sequential loop would have
// thrown, since every chunk below it was taken and runs to its end or its own throw. An
// exception wins over cancellation.
//
// By hand rather than TBB: the core does not link TBB (Embree uses it inside), and the loop
// needs the lowest chunk's exception and the cancel poll; one counter and a few threads do it.
#pragma once
#include <cstddef>
#include <type_traits>

#include "core/cancellation.h"

namespace silclip {

struct ParallelOptions {
  unsigned threads = 0;            // 0: all cores (always capped at the machine's cores)
  std::size_t chunk = 1;           // indices per chunk (0 counts as 1)
  std::size_t min_per_worker = 1;  // no more workers than n / min_per_worker (at least one)
  const CancelFlag* cancel = nullptr;
};

// The options of most of the library's loops: `threads` (0: all cores) and `cancel` as the
// caller's options give them, chunks of 64 indices, and no more workers than one per
// `min_per_worker` indices (the work one thread start pays for).
inline ParallelOptions chunked_options(unsigned threads, const CancelFlag* cancel, std::size_t min_per_worker) {
  ParallelOptions p;
  p.threads = threads;
  p.chunk = 64;
  p.min_per_worker = min_per_worker;
  p.cancel = cancel;
  return p;
}

// How many workers parallel_for will use for n indices: 1 .. cores. worker indices passed to
// the body are below this (for per-worker scratch).
unsigned parallel_workers(std::size_t n, const ParallelOptions& options);

namespace detail {
using ChunkFunction = void (*)(void* context, std::size_t begin, std::size_t end, unsigned worker);
void run_parallel_chunks(std::size_t n, const ParallelOptions& options, ChunkFunction call,
                         void* context);
}  // namespace detail

// body(begin, end, worker) for every chunk [begin, end) of [0, n).
template <class Body>
void parallel_chunks(std::size_t n, const ParallelOptions& options, Body&& body) {
  using B = std::remove_reference_t<Body>;
  detail::run_parallel_chunks(
      n, options,
      [](void* context, std::size_t begin, std::size_t end, unsigned worker) {
        (*static_cast<B*>(context))(begin, end, worker);
      },
      const_cast<void*>(static_cast<const void*>(&body)));
}

// fn(i) for every i in [0, n), chunk by chunk as above.
template <class Fn>
void parallel_for(std::size_t n, const ParallelOptions& options, Fn&& fn) {
  parallel_chunks(n, options, [&fn](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t i = begin; i < end; ++i) fn(i);
  });
}

// fn(i, worker) for every i in [0, n): the same, with the worker's index (below
// parallel_workers(n, options)) for per-worker scratch.
template <class Fn>
void parallel_for_workers(std::size_t n, const ParallelOptions& options, Fn&& fn) {
  parallel_chunks(n, options, [&fn](std::size_t begin, std::size_t end, unsigned worker) {
    for (std::size_t i = begin; i < end; ++i) fn(i, worker);
  });
}

}  // namespace silclip
