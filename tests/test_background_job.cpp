// The application's background job (app/background_job.h), which runs every long piece of the
// desktop application's work: progress seen from the polling thread, cancel (a work that reads
// the flag ends promptly; one that does not has its result dropped at the boundary), errors,
// and a job started again after it ended.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "../app/background_job.h"

using namespace silclip;

namespace {

using Clock = std::chrono::steady_clock;

// Polls `job` until it reports an outcome or `limit_s` passes; the outcome and the time taken.
template <typename R>
typename BackgroundJob<R>::Outcome wait_for(BackgroundJob<R>& job, double limit_s, double* took_s = nullptr) {
  const auto t0 = Clock::now();
  for (;;) {
    const auto o = job.poll();
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (o != BackgroundJob<R>::Outcome::None || t > limit_s) {
      if (took_s) *took_s = t;
      return o;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool eventually(const std::function<bool()>& pred, double limit_s = 5.0) {
  const auto t0 = Clock::now();
  while (!pred()) {
    if (std::chrono::duration<double>(Clock::now() - t0).count() > limit_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace

TEST(BackgroundJob, ReportsProgressAndPhaseThenItsResult) {
  BackgroundJob<int> job;
  std::atomic<int> step{0};
  ASSERT_TRUE(job.start([&](const CancelFlag&, JobProgress& p) {
    p.set(0.25, "outer hull");
    step = 1;
    while (step.load() != 2) std::this_thread::yield();
    p.set(0.75, "forest");
    step = 3;
    while (step.load() != 4) std::this_thread::yield();
    return 42;
  }));
  EXPECT_TRUE(job.running());
  EXPECT_FALSE(job.start([](const CancelFlag&, JobProgress&) { return 0; })) << "one job at a time";
  ASSERT_TRUE(eventually([&] { return step.load() == 1; }));
  EXPECT_DOUBLE_EQ(job.fraction(), 0.25);
  EXPECT_EQ(job.phase(), "outer hull");
  EXPECT_EQ(job.poll(), BackgroundJob<int>::Outcome::None) << "still working";
  step = 2;
  ASSERT_TRUE(eventually([&] { return step.load() == 3; }));
  EXPECT_DOUBLE_EQ(job.fraction(), 0.75);
  EXPECT_EQ(job.phase(), "forest");
  step = 4;
  EXPECT_EQ(wait_for(job, 5.0), BackgroundJob<int>::Outcome::Done);
  EXPECT_FALSE(job.running());
  auto r = job.take_result();
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, 42);
  EXPECT_EQ(job.poll(), BackgroundJob<int>::Outcome::None) << "an outcome is reported once";
}

TEST(BackgroundJob, ProgressIsClampedAndNeverGoesBack) {
  JobProgress p;
  p.set(0.6, "a");
  p.set(0.3);
  EXPECT_DOUBLE_EQ(p.fraction(), 0.6);
  EXPECT_EQ(p.phase(), "a");
  p.set(7.0, "b");
  EXPECT_DOUBLE_EQ(p.fraction(), 1.0);
  EXPECT_EQ(p.phase(), "b");
  p.reset();
  p.set(-1.0);
  EXPECT_DOUBLE_EQ(p.fraction(), 0.0);
}

TEST(BackgroundJob, AWorkThatReadsTheFlagEndsPromptlyWhenCancelled) {
  BackgroundJob<int> job;
  std::atomic<bool> started{false};
  job.start([&](const CancelFlag& cancel, JobProgress&) {
    started = true;
    for (;;) {  // would run forever: only the flag ends it
      throw_if_cancelled(&cancel);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return 1;
  });
  ASSERT_TRUE(eventually([&] { return started.load(); }));
  const auto t0 = Clock::now();
  job.cancel();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 0.01) << "cancel() does not wait";
  EXPECT_TRUE(job.cancel_requested());
  double took = 0;
  EXPECT_EQ(wait_for(job, 5.0, &took), BackgroundJob<int>::Outcome::Cancelled);
  EXPECT_LT(took, 0.5);
  EXPECT_FALSE(job.take_result());
  EXPECT_TRUE(job.error().empty());
}

TEST(BackgroundJob, AResultFinishedAfterTheCancelIsDropped) {
  // A lib call that does not read the flag runs to its end: the job still ends Cancelled and
  // its result is never taken for a success.
  BackgroundJob<std::string> job;
  std::atomic<bool> go{false};
  job.start([&](const CancelFlag&, JobProgress&) {
    while (!go.load()) std::this_thread::yield();
    return std::string("stale");
  });
  job.cancel();
  go = true;
  EXPECT_EQ(wait_for(job, 5.0), BackgroundJob<std::string>::Outcome::Cancelled);
  EXPECT_FALSE(job.take_result());
}

TEST(BackgroundJob, AnExceptionIsTheError) {
  BackgroundJob<int> job;
  job.start([](const CancelFlag&, JobProgress&) -> int { throw std::runtime_error("the mesh is not closed"); });
  EXPECT_EQ(wait_for(job, 5.0), BackgroundJob<int>::Outcome::Failed);
  EXPECT_EQ(job.error(), "the mesh is not closed");
  EXPECT_FALSE(job.take_result());
  // And it starts again, clean.
  ASSERT_TRUE(job.start([](const CancelFlag& cancel, JobProgress&) { return cancel.load() ? -1 : 7; }));
  EXPECT_EQ(wait_for(job, 5.0), BackgroundJob<int>::Outcome::Done);
  EXPECT_TRUE(job.error().empty());
  EXPECT_EQ(*job.take_result(), 7) << "the flag of the cancelled or failed run is reset";
}

TEST(BackgroundJob, DestroyingARunningJobCancelsIt) {
  std::atomic<bool> saw_cancel{false};
  const auto t0 = Clock::now();
  {
    BackgroundJob<int> job;
    job.start([&](const CancelFlag& cancel, JobProgress&) {
      while (!cancel.load()) std::this_thread::sleep_for(std::chrono::microseconds(200));
      saw_cancel = true;
      return 0;
    });
  }
  EXPECT_TRUE(saw_cancel.load());
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 1.0);
}
