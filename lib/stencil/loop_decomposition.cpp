// silclip — decompose_loops (paper §6): halving chords until every loop is short.
#include "stencil/loop_decomposition.h"

#include <stdexcept>
#include <string>

namespace silclip {

namespace {

// Appends the loop held in scratch[first, first + n) to `out`, split as the header says. The
// halves are built in `scratch` past its current end (the recursion is about log2(n / max)
// deep, and scratch grows by about n per level).
void split_into(std::vector<std::uint32_t>& scratch, std::size_t first, std::size_t n, std::size_t max_len,
                Contours& out) {
  if (n <= max_len) {
    out.vertices.insert(out.vertices.end(), scratch.begin() + first, scratch.begin() + first + n);
    out.loop_start.push_back(static_cast<std::uint32_t>(out.vertices.size()));
    return;
  }
  const std::size_t m = n / 2;  // n >= 4, so 2 <= m and both halves have fewer than n edges
  const std::size_t a = scratch.size();
  for (std::size_t i = 0; i <= m; ++i) scratch.push_back(scratch[first + i]);  // v_0 … v_m
  const std::size_t b = scratch.size();
  for (std::size_t i = m; i < n; ++i) scratch.push_back(scratch[first + i]);   // v_m … v_{n-1}
  scratch.push_back(scratch[first]);                                          // v_0
  split_into(scratch, a, m + 1, max_len, out);
  split_into(scratch, b, n - m + 1, max_len, out);
  scratch.resize(a);
}

}  // namespace

Contours decompose_loops(const Contours& contours, std::size_t max_loop_length) {
  if (max_loop_length < 3)
    throw std::invalid_argument("decompose_loops: max_loop_length is " + std::to_string(max_loop_length) +
                                "; it must be at least 3");
  Contours out;
  out.vertices.reserve(contours.edge_count() + contours.edge_count() / max_loop_length * 2 + 2);
  std::vector<std::uint32_t> scratch;
  for (std::size_t k = 0; k < contours.loops(); ++k) {
    const std::size_t first = contours.loop_start[k], n = contours.loop_size(k);
    if (n <= max_loop_length) {
      out.vertices.insert(out.vertices.end(), contours.vertices.begin() + first,
                          contours.vertices.begin() + first + n);
      out.loop_start.push_back(static_cast<std::uint32_t>(out.vertices.size()));
      continue;
    }
    scratch.assign(contours.vertices.begin() + first, contours.vertices.begin() + first + n);
    split_into(scratch, 0, n, max_loop_length, out);
  }
  return out;
}

std::size_t loops_after_split(std::size_t n, std::size_t limit) {
  if (limit < 3 || n <= limit) return 1;
  const std::size_t m = n / 2;  // the halves split_into makes
  return loops_after_split(m + 1, limit) + loops_after_split(n - m + 1, limit);
}

}  // namespace silclip
