// A flat open-addressing set of ids, cleared every frame, for the duplicate-id check: no
// allocation once it has grown to a frame's item count (clear() keeps the table).
#pragma once

#include <cstddef>
#include <vector>

#include "ui/types.h"

namespace ui {

class IdSet {
 public:
  void clear() {
    std::fill(slots_.begin(), slots_.end(), Id{0});
    size_ = 0;
  }
  // Inserts `id` (nonzero); returns false when it was already present.
  bool insert(Id id) {
    // Invariant: the table is at most half full, so probing always ends at an empty slot.
    if (2 * (size_ + 1) > slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = mix(id) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == id) return false;
      if (slots_[i] == 0) {
        slots_[i] = id;
        ++size_;
        return true;
      }
    }
  }
  std::size_t size() const { return size_; }

 private:
  static std::size_t mix(Id id) { return static_cast<std::size_t>(id * 2654435761u); }
  void grow() {
    std::vector<Id> old;
    old.swap(slots_);
    slots_.assign(old.empty() ? 256 : old.size() * 2, Id{0});
    size_ = 0;
    for (Id id : old)
      if (id != 0) insert(id);
  }
  std::vector<Id> slots_;  // size a power of two; 0 marks an empty slot
  std::size_t size_ = 0;
};

}  // namespace ui
