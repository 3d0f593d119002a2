// Tests of the one parallel loop (geom/parallel_for.h): every index once, the lowest chunk's
// exception reaches the caller, cancellation between chunks.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "geom/parallel_for.h"

namespace {

using silclip::ParallelOptions;

TEST(ParallelFor, EveryIndexOnce) {
  for (unsigned threads : {0u, 1u, 2u, 3u, 64u})
    for (std::size_t chunk : {0u, 1u, 7u, 64u, 5000u})
      for (std::size_t n : {0u, 1u, 63u, 64u, 65u, 10007u}) {
        ParallelOptions options;
        options.threads = threads;
        options.chunk = chunk;
        std::vector<std::atomic<int>> hits(n);
        silclip::parallel_for(n, options, [&](std::size_t i) { hits[i].fetch_add(1); });
        for (std::size_t i = 0; i < n; ++i)
          ASSERT_EQ(hits[i].load(), 1) << "index " << i << " of " << n << ", threads " << threads << ", chunk " << chunk;
      }
}

TEST(ParallelFor, ChunksCoverTheRangeAndWorkersStayBelowTheCap) {
  ParallelOptions options;
  options.threads = 1000;
  options.chunk = 100;
  const std::size_t n = 100000;
  const unsigned workers = silclip::parallel_workers(n, options);
  EXPECT_GE(workers, 1u);
  EXPECT_LE(workers, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::atomic<int>> per_worker(workers);
  std::atomic<std::size_t> covered{0};
  silclip::parallel_chunks(n, options, [&](std::size_t begin, std::size_t end, unsigned worker) {
    ASSERT_LT(worker, workers);
    ASSERT_LE(end - begin, 100u);
    ASSERT_EQ(begin % 100, 0u);
    per_worker[worker].fetch_add(1);
    covered.fetch_add(end - begin);
  });
  EXPECT_EQ(covered.load(), n);
  options.min_per_worker = n;  // one worker
  EXPECT_EQ(silclip::parallel_workers(n, options), 1u);
  options.min_per_worker = 1;
  options.threads = 1;
  EXPECT_EQ(silclip::parallel_workers(n, options), 1u);
  EXPECT_EQ(silclip::parallel_workers(0, options), 1u);
}

TEST(ParallelFor, TheLowestChunksExceptionReachesTheCaller) {
  for (unsigned threads : {1u, 0u, 4u}) {
    ParallelOptions options;
    options.threads = threads;
    options.chunk = 16;
    std::atomic<std::size_t> ran{0};
    try {
      silclip::parallel_for(100000, options, [&](std::size_t i) {
        ran.fetch_add(1);
        if (i == 777 || i == 5000 || i == 90000) throw std::runtime_error("index " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "index 777") << "threads " << threads;
    }
    EXPECT_LT(ran.load(), 100000u);  // no further chunk started after the throw (far from the end)
  }
}

TEST(ParallelFor, AnExceptionWinsOverCancellation) {
  silclip::CancelFlag cancel{false};
  ParallelOptions options;
  options.cancel = &cancel;
  EXPECT_THROW(silclip::parallel_for(1000, options,
                                     [&](std::size_t i) {
                                       if (i == 10) {
                                         cancel = true;
                                         throw std::logic_error("ten");
                                       }
                                     }),
               std::logic_error);
}

TEST(ParallelFor, CancelledBeforeTheFirstChunk) {
  silclip::CancelFlag cancel{true};
  ParallelOptions options;
  options.cancel = &cancel;
  std::atomic<int> ran{0};
  EXPECT_THROW(silclip::parallel_for(1000, options, [&](std::size_t) { ran.fetch_add(1); }), silclip::Cancelled);
  EXPECT_EQ(ran.load(), 0);
}

TEST(ParallelFor, CancelledBetweenChunks) {
  for (unsigned threads : {1u, 0u}) {
    silclip::CancelFlag cancel{false};
    ParallelOptions options;
    options.threads = threads;
    options.chunk = 10;
    options.cancel = &cancel;
    std::atomic<std::size_t> ran{0};
    EXPECT_THROW(silclip::parallel_for(1000000, options,
                                       [&](std::size_t i) {
                                         ran.fetch_add(1);
                                         if (i == 95) cancel = true;
                                       }),
                 silclip::Cancelled);
    EXPECT_LT(ran.load(), 1000000u);
    // The chunk that saw the flag set ran to its end; no chunk starts once it is seen.
    if (threads == 1) {
      EXPECT_EQ(ran.load(), 100u);
    }
  }
}

TEST(ParallelFor, NotCancelledWhenEveryChunkRan) {
  silclip::CancelFlag cancel{false};
  ParallelOptions options;
  options.cancel = &cancel;
  options.threads = 1;
  options.chunk = 10;
  EXPECT_NO_THROW(silclip::parallel_for(10, options, [&](std::size_t i) {
    if (i == 9) cancel = true;  // set during the last chunk: nothing was skipped
  }));
}

}  // namespace

// Every parallel stage of the library takes the same flag: set, each call throws Cancelled.
#include "bake/bake_maps.h"
#include "geom/winding_number.h"
#include "hull/nesting_check.h"
#include "mesh/builtin_models.h"
#include "mesh/self_intersections.h"

namespace {

TEST(ParallelFor, EveryParallelStageCanBeCancelled) {
  const silclip::RawMesh fine = silclip::make_icosphere(5);
  silclip::RawMesh coarse = silclip::make_icosphere(2);
  for (double& x : coarse.positions) x *= 1.1;
  silclip::CancelFlag cancel{true};

  silclip::NestingOptions nesting;
  nesting.cancel = &cancel;
  EXPECT_THROW(silclip::check_enclosure(coarse, fine, nesting), silclip::Cancelled);
  nesting.cancel = nullptr;
  EXPECT_TRUE(silclip::check_enclosure(coarse, fine, nesting).nested());

  silclip::BakeOptions bake;
  bake.texels_per_face = 16;
  bake.cancel = &cancel;
  EXPECT_THROW(silclip::bake_maps(fine, coarse, bake), silclip::Cancelled);

  silclip::WindingNumberOptions winding;
  winding.cancel = &cancel;
  std::vector<double> w(fine.vertex_count());
  EXPECT_THROW(silclip::winding_numbers(coarse.positions.data(), coarse.triangles.data(), coarse.face_count(),
                                        fine.positions.data(), fine.vertex_count(), w.data(), nullptr, winding),
               silclip::Cancelled);

  EXPECT_THROW(silclip::find_self_intersections(fine.positions.data(), fine.vertex_count(), fine.triangles.data(),
                                                fine.face_count(), SIZE_MAX, &cancel),
               silclip::Cancelled);
}

}  // namespace
