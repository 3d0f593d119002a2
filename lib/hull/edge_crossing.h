// silclip — the exact edge-crossing test of the nesting check (hull/nesting_check.h, parts (b)
// and (c)): does an edge of one mesh have points strictly on the wanted side of the other?
//
// What: the passages of the closed segment through the faces of m, decided exactly (endpoints
// strictly on opposite sides of the face's plane and the line through the closed triangle, every
// sign an orient3d); a passage through a face's interior crosses; through the relative interior
// of an edge of m it crosses when, on either side, the edge is strictly outside the wedge of
// the two faces there (convex: above either plane; reflex: above both); through a corner, by
// the exact side of the perturbed corner (exact_side.h); an endpoint on m, by the side of the
// endpoint perturbed toward the other one. Non-manifold or folded wedges, and perturbed tests
// on an open mesh, are taken as crossing and counted in `unresolved`.
// Internal to the nesting check (namespace nesting).
#pragma once
#include <algorithm>
#include <cstdint>

#include "hull/exact_side.h"
#include "hull/nesting_mesh.h"

namespace silclip::nesting {

// Every face of m that the closed segment (p, r) passes through, decided exactly: p and r
// strictly on opposite sides of the face's plane (faces they touch are not passed through) and
// the line through the closed triangle. visit(f, idx, zero, k) gets idx = the face's corners
// with the first repeated, and where the line meets it: zero == 0 the interior, zero == 1 the
// edge (idx[k], idx[k+1]), zero == 2 the corner idx[k+1]; it returns false to stop.
template <typename Visit>
void for_each_passage(const Mesh& m, const double* p, const double* r, Visit&& visit) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(p[k], r[k]);
    hi[k] = std::max(p[k], r[k]);
  }
  m.hierarchy.query_box(lo, hi, [&](std::uint32_t f) {
    if (m.degenerate[f]) return true;
    const int sp = m.side(f, p), sr = m.side(f, r);
    if (sp == 0 || sr == 0 || sp == sr) return true;  // touching, or not through the plane
    const std::uint32_t* t = m.face(f);
    const std::uint32_t idx[4] = {t[0], t[1], t[2], t[0]};
    int g[3], pos = 0, neg = 0, zero = 0;
    for (int k = 0; k < 3; ++k) {
      g[k] = orient3d(p, r, m.p(idx[k]), m.p(idx[k + 1]));
      (g[k] > 0 ? pos : g[k] < 0 ? neg : zero)++;
    }
    if (pos && neg) return true;  // the line misses the triangle
    int k = 0;
    if (zero == 1)
      k = g[0] == 0 ? 0 : g[1] == 0 ? 1 : 2;
    else if (zero == 2)
      k = g[0] != 0 ? 1 : g[1] != 0 ? 2 : 0;  // g[k] == g[k+1] == 0: corner idx[k+1]
    return visit(f, idx, zero, k);
  });
}

struct EdgeResult {
  bool crossing = false;
  std::int64_t face = -1;
  int unresolved = 0;
};

// Does the edge (p, r) have points strictly on the `want` side of closed-or-open mesh m?
// cp, cr: contacts of p and r with m (contact()); seed: for the exact rays.
EdgeResult test_edge(const Mesh& m, const double* p, const double* r, std::int32_t cp,
                     std::int32_t cr, Want want, std::uint64_t seed);

}  // namespace silclip::nesting
