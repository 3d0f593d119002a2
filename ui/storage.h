// Per-window key → value state kept across frames (a tree node's open flag, a scroll offset),
// keyed by item id: a flat array sorted by key, binary-searched.
#pragma once

#include <algorithm>
#include <vector>

#include "ui/types.h"

namespace ui {

class Storage {
 public:
  int get_int(Id key, int default_value = 0) const {
    const Entry* e = find(key);
    return e ? e->i : default_value;
  }
  float get_float(Id key, float default_value = 0.0f) const {
    const Entry* e = find(key);
    return e ? e->f : default_value;
  }
  bool get_bool(Id key, bool default_value = false) const {
    return get_int(key, default_value ? 1 : 0) != 0;
  }
  void set_int(Id key, int value) { slot(key).i = value; }
  void set_float(Id key, float value) { slot(key).f = value; }
  void set_bool(Id key, bool value) { set_int(key, value ? 1 : 0); }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Id key;
    union {
      int i;
      float f;
    };
  };
  const Entry* find(Id key) const {
    auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                               [](const Entry& e, Id k) { return e.key < k; });
    return it != entries_.end() && it->key == key ? &*it : nullptr;
  }
  Entry& slot(Id key) {
    auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                               [](const Entry& e, Id k) { return e.key < k; });
    if (it == entries_.end() || it->key != key) {
      Entry e;
      e.key = key;
      e.i = 0;
      it = entries_.insert(it, e);
    }
    return *it;
  }
  std::vector<Entry> entries_;  // sorted by key, keys unique
};

}  // namespace ui
