// silclip — winding numbers along an edge (see winding_along_edge.h).
#include "hull/winding_along_edge.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "geom/point_triangle.h"

namespace silclip::nesting {

namespace {

// For an embedded surface the local tests (edge_crossing.h) decide exactly whether an edge
// reaches the wanted side. A self-intersecting surface can be crossed from winding 2 to winding 1, still
// inside, and its surface can run through the inside of its own solid, so an edge the local
// tests flag is judged again here, by the winding numbers along it (see nesting_check.h).

// Shewchuk's orient3dfast of (A, B, C, x) — the same magnitude as orient3d's determinant — and
// a bound on its rounding error (his errboundA, (7 + 56 eps) eps times the permanent).
void approximate_volume(const double* A, const double* B, const double* C, const double* x,
                        double& value, double& error) {
  const double adx = A[0] - x[0], ady = A[1] - x[1], adz = A[2] - x[2];
  const double bdx = B[0] - x[0], bdy = B[1] - x[1], bdz = B[2] - x[2];
  const double cdx = C[0] - x[0], cdy = C[1] - x[1], cdz = C[2] - x[2];
  const double bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy, ab = adx * bdy - bdx * ady;
  value = adz * bc + bdz * ca + cdz * ab;
  const double permanent = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * std::fabs(adz) +
                           (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * std::fabs(bdz) +
                           (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * std::fabs(cdz);
  error = 8 * DBL_EPSILON * permanent;
}

// Where the edge (p, r) passes through a face of one of the meshes: parameter t along the edge
// (double) with a bound on its error, and the feature passed (the face's interior, one of its
// edges or a corner), named by its corner positions so that every face through the same point
// of space names it alike (also faces whose vertices are copies under other indices).
struct Passage {
  double t = 0, err = 0;
  std::uint32_t face = 0;
  int mesh = 0;  // 0: the mesh whose winding number is judged, 1: the edge's own mesh
  int kind = 0;  // 0 the face's interior, 1 one of its edges, 2 one of its corners
  double key[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
};
// The same point of space: the same feature, of either mesh (a face of a hull is often a face
// of the original, unchanged).
bool same_point(const Passage& x, const Passage& y) {
  if (x.kind != y.kind) return false;
  for (int k = 0; k < 9; ++k)
    if (x.key[k] != y.key[k]) return false;
  return true;
}
bool feature_less(const Passage& x, const Passage& y) {
  if (x.kind != y.kind) return x.kind < y.kind;
  for (int k = 0; k < 9; ++k)
    if (x.key[k] != y.key[k]) return x.key[k] < y.key[k];
  if (x.mesh != y.mesh) return x.mesh < y.mesh;
  return x.err < y.err;
}

// Every face of m that the edge (p, r) passes through: its endpoints strictly on opposite sides
// of the face's plane and the line through the closed triangle (all exact). Faces through an
// endpoint or containing the edge are not passed through (the edge touches them).
void collect_passages(const Mesh& m, int which, const double* p, const double* r,
                      std::vector<Passage>& out) {
  for_each_passage(m, p, r, [&](std::uint32_t f, const std::uint32_t* idx, int zero, int k) {
    const double* c[4] = {m.p(idx[0]), m.p(idx[1]), m.p(idx[2]), m.p(idx[3])};
    Passage x;
    x.face = f;
    x.mesh = which;
    x.kind = zero;
    std::vector<const double*> corners;
    if (zero == 0) {
      corners = {c[0], c[1], c[2]};
    } else if (zero == 1) {
      corners = {c[k], c[k + 1]};
    } else {
      corners = {c[k + 1]};
    }
    std::sort(corners.begin(), corners.end(), [](const double* u, const double* v) {
      return std::lexicographical_compare(u, u + 3, v, v + 3);
    });
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (int j = 0; j < 3; ++j) x.key[3 * i + j] = corners[i][j];
    // t = |V(p)| / (|V(p)| + |V(r)|), V the signed volumes against the face's plane: the two
    // have opposite signs, so the sum does not cancel; its error follows from theirs.
    double vp, ep, vr, er;
    approximate_volume(c[0], c[1], c[2], p, vp, ep);
    approximate_volume(c[0], c[1], c[2], r, vr, er);
    const double sum = std::fabs(vp) + std::fabs(vr);
    x.t = sum > 0 ? std::fabs(vp) / sum : 0.5;
    x.err = sum > 0 ? (ep + er) / sum + 4 * DBL_EPSILON : INFINITY;
    out.push_back(x);
    return true;
  });
}

double max_abs3(const double* p, const double* r) {
  double a = 0;
  for (int k = 0; k < 3; ++k) a = std::max({a, std::fabs(p[k]), std::fabs(r[k])});
  return a;
}

double segment_distance2(const double* a, const double* b, const double* q) {
  const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double s = dd > 0 ? (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / dd : 0;
  s = std::max(0.0, std::min(1.0, s));
  double e2 = 0;
  for (int k = 0; k < 3; ++k) e2 += (w[k] - s * d[k]) * (w[k] - s * d[k]);
  return e2;
}

// What an interval of an edge shows of mesh m.
enum class Seen { kNot, kWanted, kUndecided };

Seen seen(const Classification& c, Want want) {
  if (!c.resolved) return Seen::kUndecided;
  return strictly(c, want) ? Seen::kWanted : Seen::kNot;
}

// The side of m of the open interval of the edge (p, r) whose (rounded) midpoint is x, given
// that no face of m is passed through inside the interval. The rounded x is classified
// exactly, and stands for the interval when no face of m comes within `h` of it (h well above
// the rounding of x and of the distance); an interval lying in a face of m (the edge in the
// face's plane, x inside the face) is on the surface. Anything else near x: undecided.
Seen interval_side(const Mesh& m, const double* p, const double* r, const double* x, Want want,
                   std::uint64_t seed) {
  const double h = 64 * DBL_EPSILON * std::max(max_abs3(p, r), m.hierarchy.max_abs());
  const double lo[3] = {x[0] - h, x[1] - h, x[2] - h}, hi[3] = {x[0] + h, x[1] + h, x[2] + h};
  bool near = false, on = false;
  m.hierarchy.query_box(lo, hi, [&](std::uint32_t f) {
    if (m.degenerate[f]) return true;
    const std::uint32_t* t = m.face(f);
    if (m.side(f, p) == 0 && m.side(f, r) == 0) {  // the edge in the face's plane
      if (in_closed_face(m, f, x, nullptr)) on = true;
      // Along an edge (u, v) of the face, on the edge's line (exact): compare x with u and v
      // along the line's main axis, where rounding moves x by far less than the interval.
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(r[k] - p[k]) > std::fabs(r[axis] - p[axis])) axis = k;
      for (int k = 0; k < 3 && !on; ++k) {
        const double *u = m.p(t[k]), *v = m.p(t[(k + 1) % 3]);
        on = collinear3d(p, r, u) && collinear3d(p, r, v) && std::min(u[axis], v[axis]) <= x[axis] &&
             x[axis] <= std::max(u[axis], v[axis]);
      }
      if (on) return false;
    }
    if (point_triangle_distance2(m.p(t[0]), m.p(t[1]), m.p(t[2]), x) <= 4 * h * h) near = true;
    return true;
  });
  if (on) return Seen::kNot;  // on the surface: neither strictly outside nor strictly inside
  if (near) return Seen::kUndecided;
  const Classification c = classify(m, x, nullptr, seed);
  if (c.resolved && c.on_surface) return Seen::kUndecided;
  return seen(c, want);
}

// The winding number of the closed mesh `own` just outside its edge (ia, ib) — in the outer
// sector of the wedge of its two faces — at the interval whose rounded midpoint is x and half
// length (in space) `half`, given that no face of `own` is passed through inside the interval.
// Probes a point y at a distance s from x: y is checked exactly to be in the outer sector
// (above the plane of either face at a convex edge, above both at a reflex one), and s is a
// quarter of the distance from x to every other face of `own` and to the other edges of the
// two faces, so that the outer sector is all that lies between x and y; y is then classified
// exactly. Returns false when that cannot be arranged (a non-manifold or folded edge, another
// face within a few thousand ulps of x).
bool sector_winding(const Mesh& own, std::uint32_t ia, std::uint32_t ib, const double* x,
                    double half, std::uint64_t seed, int& winding) {
  const EdgeFace key{std::min(ia, ib), std::max(ia, ib), 0};
  auto it = std::lower_bound(own.edge_faces.begin(), own.edge_faces.end(), key, edge_less);
  std::uint32_t f = UINT32_MAX, g = UINT32_MAX;
  int faces = 0;
  for (; it != own.edge_faces.end() && it->lo == key.lo && it->hi == key.hi; ++it, ++faces)
    (own.has_directed(it->face, ia, ib) ? f : g) = it->face;
  if (faces != 2 || f == UINT32_MAX || g == UINT32_MAX || !own.has_directed(g, ib, ia) ||
      own.degenerate[f] || own.degenerate[g])
    return false;
  const std::uint32_t cf = own.apex(f, ia, ib), cg = own.apex(g, ia, ib);
  const int bend = own.side(f, own.p(cg));  // < 0 convex, > 0 reflex, 0 flat or folded
  if (bend == 0 && own.side(g, own.p(cf)) == 0 && !own.opposite_across(ia, ib, cf, cg)) return false;  // folded
  // The room around x: the other faces, and the other edges of f and g.
  double room2 = half * half;
  for (const std::uint32_t c : {cf, cg})
    for (const std::uint32_t v : {ia, ib}) room2 = std::min(room2, segment_distance2(own.p(c), own.p(v), x));
  const double room0 = std::sqrt(room2);
  const double lo[3] = {x[0] - room0, x[1] - room0, x[2] - room0};
  const double hi[3] = {x[0] + room0, x[1] + room0, x[2] + room0};
  own.hierarchy.query_box(lo, hi, [&](std::uint32_t e) {
    if (e == f || e == g) return true;
    const std::uint32_t* t = own.face(e);
    room2 = std::min(room2, point_triangle_distance2(own.p(t[0]), own.p(t[1]), own.p(t[2]), x));
    return true;
  });
  const double room = std::sqrt(room2);
  const double scale = std::max(own.hierarchy.max_abs(), std::fabs(x[0]) + std::fabs(x[1]) + std::fabs(x[2]));
  if (!(room > 4096 * DBL_EPSILON * scale)) return false;
  auto normal = [&](std::uint32_t face, double n[3]) {
    const std::uint32_t* t = own.face(face);
    const double *A = own.p(t[0]), *B = own.p(t[1]), *C = own.p(t[2]);
    const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]}, w[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) n[k] /= len;
  };
  double nf[3], ng[3], dir[3];
  normal(f, nf);
  normal(g, ng);
  for (int k = 0; k < 3; ++k) dir[k] = bend > 0 ? nf[k] + ng[k] : nf[k];
  const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (!(len > 0)) return false;
  const double s = room / 4;
  double y[3];
  for (int k = 0; k < 3; ++k) y[k] = x[k] + s * dir[k] / len;
  const bool outer_sector = bend > 0 ? own.side(f, y) > 0 && own.side(g, y) > 0
                                     : own.side(f, y) > 0 || (bend < 0 && own.side(g, y) > 0);
  if (!outer_sector) return false;
  const Classification c = classify(own, y, nullptr, seed);
  if (!c.resolved || c.on_surface) return false;
  winding = c.winding;
  return true;
}

}  // namespace

// Judges the edge (p, r) by the winding numbers of the closed mesh m along it: does some part
// of it lie strictly on the `want` side of m? The edge is cut at its passages through faces of
// m (and of `own`, below) sorted by t; the end intervals are decided exactly by the perturbed
// endpoints p + ε(r − p) and r + ε(p − r), the others by interval_side at their midpoints. Two
// consecutive passages through different features whose parameters are not separated by
// their error bounds leave the interval between them undecided.
// own (part (c) when `outer` self-intersects): the edge is edge (ia, ib) of the closed mesh
// `own`, and an interval strictly inside m counts only where the winding number of `own` just
// outside its surface there is <= 0, that is where the surface of `own` bounds its solid.
// Undecided intervals count as reaching the wanted side and in `unresolved`.
EdgeResult judge_by_winding(const Mesh& m, const double* p, const double* r, Want want,
                            std::uint64_t seed, const Mesh* own, std::uint32_t ia,
                            std::uint32_t ib) {
  EdgeResult out;
  std::vector<Passage> passages;
  collect_passages(m, 0, p, r, passages);
  if (own) collect_passages(*own, 1, p, r, passages);
  // One passage per point: of m where m has it, with the best t.
  std::sort(passages.begin(), passages.end(), feature_less);
  passages.erase(std::unique(passages.begin(), passages.end(), same_point), passages.end());
  std::sort(passages.begin(), passages.end(), [](const Passage& x, const Passage& y) {
    return x.t != y.t ? x.t < y.t : feature_less(x, y);
  });
  const std::size_t n = passages.size();
  double length = 0;
  for (int k = 0; k < 3; ++k) length += (r[k] - p[k]) * (r[k] - p[k]);
  length = std::sqrt(length);
  // A face of m next to interval i (between passages i - 1 and i), for the report.
  auto face_at = [&](std::size_t i) -> std::int64_t {
    for (std::size_t j : {i, i - 1})
      if (j < n && passages[j].mesh == 0) return passages[j].face;
    for (const Passage& x : passages)
      if (x.mesh == 0) return x.face;
    return -1;
  };
  for (std::size_t i = 0; i <= n; ++i) {  // interval i: from passage i - 1 (or p) to i (or r)
    const double t0 = i == 0 ? 0 : passages[i - 1].t, t1 = i == n ? 1 : passages[i].t;
    const double e0 = i == 0 ? 0 : passages[i - 1].err, e1 = i == n ? 0 : passages[i].err;
    const bool separated = (t1 - e1) - (t0 + e0) > 4 * DBL_EPSILON;
    const double tm = 0.5 * (t0 + t1);
    double x[3];
    for (int k = 0; k < 3; ++k) x[k] = p[k] + tm * (r[k] - p[k]);
    Seen s;
    if (i == 0) {
      s = seen(classify(m, p, r, seed), want);
    } else if (i == n) {
      s = seen(classify(m, r, p, seed + 1), want);
    } else if (!separated) {
      s = Seen::kUndecided;
    } else {
      s = interval_side(m, p, r, x, want, seed + 2 + i);
    }
    if (s == Seen::kWanted && own) {  // does the surface of `own` bound its solid here?
      int w = 0;
      if (!separated || !sector_winding(*own, ia, ib, x, 0.5 * (t1 - t0) * length, seed + 3 + n + i, w))
        s = Seen::kUndecided;
      else if (w >= 1)
        s = Seen::kNot;  // buried inside its own solid: all around it is enclosed
    }
    if (s == Seen::kNot) continue;
    if (s == Seen::kUndecided) ++out.unresolved;
    if (!out.crossing) {
      out.crossing = true;
      out.face = face_at(i);
    }
  }
  return out;
}

}  // namespace silclip::nesting
