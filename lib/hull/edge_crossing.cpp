// silclip — the exact edge-crossing test (see edge_crossing.h).
#include "hull/edge_crossing.h"

#include <algorithm>
#include <cstdint>

namespace silclip::nesting {

// Does the edge (p, r) have points strictly on the `want` side of closed-or-open mesh m?
// cp, cr: contacts of p and r with m.
EdgeResult test_edge(const Mesh& m, const double* p, const double* r, std::int32_t cp,
                     std::int32_t cr, Want want, std::uint64_t seed) {
  EdgeResult out;
  auto wanted = [&](int s) { return want == Want::kOutside ? s > 0 : s < 0; };
  // The wedge at edge (a, b) of face f, crossed by the line through its relative interior.
  auto wedge_reached = [&](std::uint32_t f, std::uint32_t a, std::uint32_t b) {
    const EdgeFace key{std::min(a, b), std::max(a, b), 0};
    auto it = std::lower_bound(m.edge_faces.begin(), m.edge_faces.end(), key, edge_less);
    std::uint32_t other = UINT32_MAX;
    int faces = 0;
    for (; it != m.edge_faces.end() && it->lo == key.lo && it->hi == key.hi; ++it, ++faces)
      if (it->face != f) other = it->face;
    if (faces != 2 || other == UINT32_MAX || !m.has_directed(other, b, a) || m.degenerate[other]) {
      ++out.unresolved;
      return true;
    }
    const std::uint32_t d = m.apex(other, a, b);
    const int bend = m.side(f, m.p(d));  // < 0 convex, > 0 reflex, 0 flat (or folded)
    if (bend == 0 && !m.opposite_across(a, b, m.apex(f, a, b), d)) {  // folded: the faces lie on each other
      ++out.unresolved;
      return true;
    }
    for (const double* x : {r, p}) {
      const int s1 = m.side(f, x), s2 = m.side(other, x);
      const bool reached = bend == 0 ? wanted(s1)
                           : (bend < 0) == (want == Want::kOutside)
                               ? wanted(s1) || wanted(s2)   // convex & outside, reflex & inside
                               : wanted(s1) && wanted(s2);  // reflex & outside, convex & inside
      if (reached) return true;
    }
    return false;
  };
  auto perturbed_reached = [&](const double* base, const double* toward) {
    if (!m.closed) {  // no exact winding number: conservative
      ++out.unresolved;
      return true;
    }
    const Classification c = classify(m, base, toward, seed);
    if (!c.resolved) {
      ++out.unresolved;
      return true;
    }
    return strictly(c, want);
  };

  for_each_passage(m, p, r, [&](std::uint32_t f, const std::uint32_t* idx, int zero, int k) {
    bool reached;
    if (zero == 0) {
      reached = true;  // through the interior of the face: transversal
    } else if (zero == 1) {
      reached = wedge_reached(f, idx[k], idx[k + 1]);
    } else {  // through the corner shared by the two edges with g == 0
      const double* corner = m.p(idx[k + 1]);
      reached = perturbed_reached(corner, r) || perturbed_reached(corner, p);
    }
    if (reached) {
      out.crossing = true;
      out.face = f;
    }
    return !reached;
  });
  if (out.crossing) return out;
  // An endpoint on the surface: does the edge leave it to the wanted side?
  for (int end = 0; end < 2; ++end) {
    const double* e = end == 0 ? p : r;
    const double* o = end == 0 ? r : p;
    const std::int32_t c = end == 0 ? cp : cr;
    if (c == kNone) continue;
    bool reached;
    if (c >= 0) {
      reached = wanted(m.side(static_cast<std::uint32_t>(c), o));
    } else if (!m.closed) {  // on an edge or corner of an open mesh: skipped
      ++out.unresolved;
      continue;
    } else {
      reached = perturbed_reached(e, o);
    }
    if (reached) {
      out.crossing = true;
      out.face = c >= 0 ? c : -1;
      return out;
    }
  }
  return out;
}

}  // namespace silclip::nesting
