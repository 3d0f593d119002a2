#include "mesh/half_edges.h"

#include <algorithm>
#include <numeric>

namespace silclip {

HalfEdgeIndex index_half_edges(const std::uint32_t* t, std::size_t nf) {
  const std::size_t nh = 3 * nf;
  HalfEdgeIndex ix;
  std::vector<std::uint64_t> key(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    const std::uint64_t a = t[h], b = t[he_next(h)];
    key[h] = a < b ? (a << 32 | b) : (b << 32 | a);
  }
  ix.order.resize(nh);
  std::iota(ix.order.begin(), ix.order.end(), 0u);
  std::sort(ix.order.begin(), ix.order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
  ix.opposite.assign(nh, -1);
  ix.multiplicity.assign(nh, 0);
  for (std::size_t i = 0; i < nh;) {
    std::size_t j = i;
    while (j < nh && key[ix.order[j]] == key[ix.order[i]]) ++j;
    ix.run_start.push_back(static_cast<std::uint32_t>(i));
    for (std::size_t k = i; k < j; ++k) ix.multiplicity[ix.order[k]] = static_cast<std::uint32_t>(j - i);
    if (j - i == 2) {
      const std::uint32_t h0 = ix.order[i], h1 = ix.order[i + 1];
      if (t[h0] != t[h1]) {  // opposite directions
        ix.opposite[h0] = h1;
        ix.opposite[h1] = h0;
      }
    }
    i = j;
  }
  ix.run_start.push_back(static_cast<std::uint32_t>(nh));
  return ix;
}

std::vector<std::uint32_t> corner_fans(const HalfEdgeIndex& ix) {
  const std::size_t nh = ix.opposite.size();
  std::vector<std::uint32_t> parent(nh);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](std::size_t a, std::size_t b) {
    const std::uint32_t ra = find(static_cast<std::uint32_t>(a)), rb = find(static_cast<std::uint32_t>(b));
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  };
  // Corner h of a face is the corner at vertex from(h). Across an interior edge a→b (h) / b→a (o):
  // a's corners are h and next(o); b's corners are next(h) and o.
  for (std::size_t h = 0; h < nh; ++h) {
    const std::int64_t o = ix.opposite[h];
    if (o < 0 || static_cast<std::size_t>(o) < h) continue;
    unite(h, he_next(static_cast<std::size_t>(o)));
    unite(he_next(h), static_cast<std::size_t>(o));
  }
  for (std::size_t h = 0; h < nh; ++h) parent[h] = find(static_cast<std::uint32_t>(h));
  return parent;
}

}  // namespace silclip
