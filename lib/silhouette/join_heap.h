// silclip — the heap of candidate joins of the forest build (forest_builder.h, Sander et al.
// 2000 §5.2): a 4-ary min-heap of 20-byte entries.
//
// Order: by (delta, a, b), a total order on the entries that can be valid at one time (the
// build keeps at most one valid candidate per pair of roots), so the sequence of valid entries
// popped depends only on the set of valid entries pushed — not on the order of the pushes, the
// heap's shape, a batch built at once (assign) or the stale entries dropped (purge). That is
// what lets the build compute its candidates on several threads and still give one forest for
// any thread count.
//
// Layout: delta as two 32-bit words (no 8-byte alignment: 20 bytes an entry instead of 24), the
// roots a, b, and a tag the builder packs (its op and staleness stamp). Four children a level:
// half the depth of a binary heap, and a node's four children lie in 80 contiguous bytes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace silclip {

struct CandidateJoin {
  std::uint32_t delta_bits[2];  // the double delta, by memcpy
  std::uint32_t a, b;
  std::uint32_t tag;  // the builder's: op, exact flag and stamp

  double delta() const {
    double d;
    std::memcpy(&d, delta_bits, sizeof d);
    return d;
  }
  void set_delta(double d) { std::memcpy(delta_bits, &d, sizeof d); }
};
static_assert(sizeof(CandidateJoin) == 20, "a candidate join is 20 bytes");

// x before y in the heap's total order.
inline bool join_before(const CandidateJoin& x, const CandidateJoin& y) {
  const double dx = x.delta(), dy = y.delta();
  if (dx != dy) return dx < dy;
  if (x.a != y.a) return x.a < y.a;
  return x.b < y.b;
}

class JoinHeap {
 public:
  bool empty() const { return v_.empty(); }
  std::size_t size() const { return v_.size(); }
  const CandidateJoin& top() const { return v_.front(); }

  void push(const CandidateJoin c) {
    std::size_t i = v_.size();
    v_.push_back(c);
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!join_before(c, v_[p])) break;
      v_[i] = v_[p];
      i = p;
    }
    v_[i] = c;
  }

  void pop() {
    const CandidateJoin last = v_.back();
    v_.pop_back();
    if (!v_.empty()) sift_down(0, last);
  }

  // Replaces the contents by `entries` (taken over), heapified bottom-up in linear time.
  void assign(std::vector<CandidateJoin>&& entries) {
    v_ = std::move(entries);
    heapify();
  }

  // Drops every entry for which stale(entry) holds and heapifies the rest; the storage shrinks
  // to the survivors (with room for as many pushes again) when that frees more than half.
  template <class Stale>
  void purge(Stale&& stale) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < v_.size(); ++i)
      if (!stale(v_[i])) v_[k++] = v_[i];
    v_.resize(k);
    if (v_.capacity() > 4 * k + 1024) {
      std::vector<CandidateJoin> smaller;
      smaller.reserve(2 * k + 1024);
      smaller.assign(v_.begin(), v_.end());
      v_.swap(smaller);
    }
    heapify();
  }

  std::size_t bytes() const { return v_.capacity() * sizeof(CandidateJoin); }
  void release() { std::vector<CandidateJoin>().swap(v_); }  // empty, and its storage freed

 private:
  void sift_down(std::size_t i, const CandidateJoin c) {  // c by value: it may be v_[i]
    const std::size_t n = v_.size();
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + 4 < n ? first + 4 : n;
      for (std::size_t j = first + 1; j < end; ++j)
        if (join_before(v_[j], v_[best])) best = j;
      if (!join_before(v_[best], c)) break;
      v_[i] = v_[best];
      i = best;
    }
    v_[i] = c;
  }

  void heapify() {
    if (v_.size() < 2) return;
    for (std::size_t i = (v_.size() - 2) / 4 + 1; i-- > 0;) sift_down(i, v_[i]);
  }

  std::vector<CandidateJoin> v_;
};

}  // namespace silclip
