// silclip — BackgroundJob: one piece of the application's work on a thread of its own (the hull
// and forest build, a bake, a nesting check, a glTF export), polled from the main thread.
//
// Contract:
//   * start(work) runs work(cancel, progress) on a new thread. `work` passes `cancel` to the lib
//     functions that take a `const CancelFlag*` (core/cancellation.h: they throw Cancelled) and
//     may call throw_if_cancelled(&cancel) between its own steps; it reports `progress` (a
//     fraction in [0, 1] and the phase's name) as it goes. Its return value is the result; an
//     exception it throws is the error (Cancelled: the job was cancelled).
//   * cancel() asks the work to stop and never waits. Whatever the work does afterwards, the
//     job ends Cancelled: a result it still returns (a lib call that does not read the flag
//     runs to its end) is dropped at that boundary, never taken for a success.
//   * The main thread polls: running() from start() until poll() has seen the end; poll()
//     joins a thread that has already returned (so it never waits) and says once how the job
//     ended — Done (take_result()), Failed (error()) or Cancelled; otherwise it returns None.
//   * The destructor cancels and joins: destroy a job when running() is false (the application
//     keeps a replaced model until then), else it waits for the work to notice the flag.
//
// One job runs at a time per object; the object must not move while it runs (the thread holds
// its address).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "core/cancellation.h"

namespace silclip {

// What a running job says of itself: written by its worker, read by the main thread.
class JobProgress {
 public:
  // `fraction` in [0, 1] (clamped; it never goes back), `phase` what is being done ("" keeps
  // the current phase).
  void set(double fraction, const std::string& phase = {}) {
    std::lock_guard<std::mutex> lock(mutex_);
    fraction_ = std::max(fraction_, std::min(1.0, std::max(0.0, fraction)));
    if (!phase.empty()) phase_ = phase;
  }
  double fraction() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return fraction_;
  }
  std::string phase() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return phase_;
  }
  void reset() {
    std::lock_guard<std::mutex> lock(mutex_);
    fraction_ = 0.0;
    phase_.clear();
  }

 private:
  mutable std::mutex mutex_;
  double fraction_ = 0.0;
  std::string phase_;
};

template <typename Result>
class BackgroundJob {
 public:
  enum class Outcome { None, Done, Failed, Cancelled };
  using Work = std::function<Result(const CancelFlag& cancel, JobProgress& progress)>;

  BackgroundJob() = default;
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;
  ~BackgroundJob() {
    cancel();
    if (thread_.joinable()) thread_.join();
  }

  // Starts `work`; false (nothing started) while a job is running().
  bool start(Work work) {
    if (thread_.joinable()) return false;
    cancel_.store(false);
    finished_.store(false);
    progress_.reset();
    result_.reset();
    error_.clear();
    cancelled_ = false;
    seconds_ = 0.0;
    started_ = std::chrono::steady_clock::now();
    thread_ = std::thread([this, work = std::move(work)] {
      try {
        result_ = std::make_unique<Result>(work(cancel_, progress_));
      } catch (const Cancelled&) {
        cancelled_ = true;
      } catch (const std::exception& e) {
        error_ = e.what();
        if (error_.empty()) error_ = "failed";
      } catch (...) {
        error_ = "failed";
      }
      seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
      finished_.store(true, std::memory_order_release);
    });
    return true;
  }

  // Asks the work to stop (it ends Cancelled); returns at once.
  void cancel() { cancel_.store(true); }
  bool cancel_requested() const { return cancel_.load(); }

  // Started and its end not yet seen by poll().
  bool running() const { return thread_.joinable(); }
  // The worker has returned; poll() will report it.
  bool finished() const { return running() && finished_.load(std::memory_order_acquire); }

  // Main thread: once the worker has returned, joins it and reports how it ended (once).
  Outcome poll() {
    if (!finished()) return Outcome::None;
    thread_.join();
    if (cancel_.load() || cancelled_) {
      result_.reset();
      error_.clear();
      return Outcome::Cancelled;
    }
    if (!result_) return Outcome::Failed;
    return Outcome::Done;
  }

  // After poll() said Done: the result (null afterwards, or after any other outcome).
  std::unique_ptr<Result> take_result() { return std::move(result_); }
  // After poll() said Failed: why.
  const std::string& error() const { return error_; }
  // While running: the worker's own report; the seconds since start().
  double fraction() const { return progress_.fraction(); }
  std::string phase() const { return progress_.phase(); }
  double elapsed_s() const {
    if (!running()) return seconds_;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }
  // After poll(): how long the work took.
  double seconds() const { return seconds_; }

 private:
  std::thread thread_;
  CancelFlag cancel_{false};
  std::atomic<bool> finished_{false};
  JobProgress progress_;
  // Written by the worker before finished_, read by the main thread after the join.
  std::unique_ptr<Result> result_;
  std::string error_;
  bool cancelled_ = false;
  double seconds_ = 0.0;
  std::chrono::steady_clock::time_point started_{};
};

}  // namespace silclip
