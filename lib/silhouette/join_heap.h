// silclip — the queue of candidate joins of the forest build (forest_builder.h, Sander et al.
// 2000 §5.2): per root a small heap of the candidates it made, and one heap over the roots'
// best candidates.
//
// Order: by (delta, a, b), a total order on the candidates that can be valid at one time (the
// build keeps at most one valid candidate per pair of roots), so the sequence of valid
// candidates taken depends only on the set of valid candidates queued — not on the order they
// were queued in, on the heaps' shapes or on candidates dropped as stale. That lets the build
// evaluate its candidates on several threads and still give one forest for any thread count.
//
// Two levels: the candidates a root makes when it changes are all (root, x) for its neighbours
// x, and all of them go stale at once when the root changes again. So each root keeps its own
// in a 4-ary heap of 12-byte entries (QueuedJoin: delta, partner, op), replaced whole when the
// root changes or dropped when it stops being a root, and the build's heap (JoinHeap) holds one
// 20-byte entry per root with candidates: the best of them. A root's candidates that go stale
// are never sifted through a heap of every candidate; the large heap is one entry per root.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace silclip {

// The 4-ary heap on v[0, n) with `before` the order (the first element first).
template <class T, class Before>
void heap4_sift_down(T* v, std::size_t n, std::size_t i, const T c, Before before) {
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    const std::size_t end = first + 4 < n ? first + 4 : n;
    for (std::size_t j = first + 1; j < end; ++j)
      if (before(v[j], v[best])) best = j;
    if (!before(v[best], c)) break;
    v[i] = v[best];
    i = best;
  }
  v[i] = c;
}

template <class T, class Before>
void heap4_make(T* v, std::size_t n, Before before) {
  if (n < 2) return;
  for (std::size_t i = (n - 2) / 4 + 1; i-- > 0;) heap4_sift_down(v, n, i, v[i], before);
}

// Removes v[0]: n becomes n − 1.
template <class T, class Before>
void heap4_pop(T* v, std::size_t& n, Before before) {
  --n;
  if (n > 0) heap4_sift_down(v, n, 0, v[n], before);
}

inline double read_delta(const std::uint32_t bits[2]) {
  double d;
  std::memcpy(&d, bits, sizeof d);
  return d;
}
inline void write_delta(std::uint32_t bits[2], double d) { std::memcpy(bits, &d, sizeof d); }

// One candidate in its root's heap: the partner root and the join's op (partner << 2 | op).
struct QueuedJoin {
  std::uint32_t delta_bits[2];
  std::uint32_t partner_op;
  double delta() const { return read_delta(delta_bits); }
};
static_assert(sizeof(QueuedJoin) == 12, "a queued join is 12 bytes");

// In one root's heap a is the root: (delta, b) is the order (delta, a, b).
inline bool queued_before(const QueuedJoin& x, const QueuedJoin& y) {
  const double dx = x.delta(), dy = y.delta();
  if (dx != dy) return dx < dy;
  return x.partner_op < y.partner_op;  // the partner in the high bits
}

// An entry of the build's heap: a root's best candidate (a the root, b the partner).
struct CandidateJoin {
  std::uint32_t delta_bits[2];
  std::uint32_t a, b;
  std::uint32_t tag;  // the builder's: op, exact flag and stamp
  double delta() const { return read_delta(delta_bits); }
  void set_delta(double d) { write_delta(delta_bits, d); }
};
static_assert(sizeof(CandidateJoin) == 20, "a candidate join is 20 bytes");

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
    std::size_t n = v_.size();
    heap4_pop(v_.data(), n, join_before);
    v_.pop_back();
  }

  // Replaces the contents by `entries` (taken over), heapified bottom-up in linear time.
  void assign(std::vector<CandidateJoin>&& entries) {
    v_ = std::move(entries);
    heap4_make(v_.data(), v_.size(), join_before);
  }

  std::size_t bytes() const { return v_.capacity() * sizeof(CandidateJoin); }
  void release() { std::vector<CandidateJoin>().swap(v_); }  // empty, and its storage freed

 private:
  std::vector<CandidateJoin> v_;
};

}  // namespace silclip
