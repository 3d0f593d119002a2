// silclip — stopping a long build from another thread. The application drops a model whose
// hulls or forest are still being built (another model opened, the window closed): the builds
// poll a flag between their steps and throw Cancelled, so the thread ends within a step instead
// of finishing work nobody will see. A null flag (every command-line use) is never cancelled.
#pragma once
#include <atomic>
#include <stdexcept>

namespace silclip {

using CancelFlag = std::atomic<bool>;

class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

inline bool cancel_requested(const CancelFlag* flag) { return flag && flag->load(std::memory_order_relaxed); }
inline void throw_if_cancelled(const CancelFlag* flag) {
  if (cancel_requested(flag)) throw Cancelled();
}

}  // namespace silclip
