// silclip — the nesting check (see nesting_check.h).
//
// Layout: a small face hierarchy with box and segment queries; the exact local tests (point on
// a face, side of a perturbed point by an exact ray, wedge at an edge); then the three parts
// (points, inner edges, outer edges), each run over worker threads into per-item results that
// are reduced in index order, so the report does not depend on scheduling; and, for
// self-intersecting meshes, the winding numbers along the edges the local tests flagged
// (judge_by_winding), which replace those edges' results before the reduction.
//
// Measured (2-core machine, -O2, seconds; points = vertices + face centroids of the inner mesh;
// "generalised" and "exact" are NestingOptions::Winding):
//   case                                                    points  generalised (points)  exact
//   holes3 (188,416 faces) in its 500-face outer hull      282,620   1.84  (1.51)   0.87
//   holes3 in its 2,000-face outer hull                    282,620   3.65  (3.60)   1.16
//   holes3 in its 20,000-face outer level                  282,620  10.73 (10.44)   2.12
//   holes3 around its 500-face inner hull                      746   0.80  (0.60)   0.48
//   Stanford bunny (69,451 faces) in a 1,280-face sphere    105,398   0.43  (0.34)   0.17
// The edge parts take 0.05–0.5 s of these. The generalised winding numbers alone, hierarchical
// against brute force: 1.45 / 1.76 s at 500 faces, 4.06 / 7.84 s at 2,000 (tight hulls: every
// point is close to the surface, so few nodes can be capped), 0.32 / 1.54 s for the bunny in
// the 1,280-face sphere.
#include "hull/nesting_check.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#include "geom/robust_predicates.h"
#include "geom/winding_number.h"
#include "core/input_error.h"
#include "mesh/self_intersections.h"

namespace silclip {

namespace {

// ---- small helpers ------------------------------------------------------------------------

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform01(std::uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

unsigned thread_count(unsigned requested, std::size_t items, std::size_t per_thread) {
  unsigned t = requested ? requested : std::thread::hardware_concurrency();
  t = std::max(1u, std::min(t, 64u));
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(t, items / per_thread)));
}

// Calls fn(i) for i in [0, n) on `threads` threads, in chunks taken in increasing order.
template <class Fn>
void parallel_for(std::size_t n, unsigned threads, Fn&& fn) {
  constexpr std::size_t kChunk = 64;
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + kChunk);
      for (std::size_t i = begin; i < end; ++i) fn(i);
    }
  };
  if (threads <= 1) return work();
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

// ---- a mesh with what the exact tests need -------------------------------------------------

// Closed boxes over faces, median split of the centroids along the longest axis. Boxes are the
// exact min and max of the corner coordinates, so a box query is an exact filter; the segment
// query (for long rays) pads them by `margin`, far more than the rounding of its slab test.
class FaceHierarchy {
 public:
  struct Node {
    double lo[3], hi[3];
    std::uint32_t first = 0, count = 0, right = 0;  // right == 0: a leaf
  };

  FaceHierarchy(const double* positions, const std::uint32_t* triangles, std::size_t face_count)
      : positions_(positions), triangles_(triangles), order_(face_count) {
    for (std::size_t f = 0; f < face_count; ++f) order_[f] = static_cast<std::uint32_t>(f);
    boxes_.resize(6 * face_count);
    for (std::size_t f = 0; f < face_count; ++f) {
      double* b = &boxes_[6 * f];
      for (int k = 0; k < 3; ++k) {
        b[k] = INFINITY;
        b[3 + k] = -INFINITY;
      }
      for (int c = 0; c < 3; ++c) {
        const double* p = positions + 3 * static_cast<std::size_t>(triangles[3 * f + c]);
        for (int k = 0; k < 3; ++k) {
          b[k] = std::min(b[k], p[k]);
          b[3 + k] = std::max(b[3 + k], p[k]);
          max_abs_ = std::max(max_abs_, std::fabs(p[k]));
        }
      }
    }
    if (face_count) build(0, static_cast<std::uint32_t>(face_count));
    if (!nodes_.empty()) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (nodes_[0].hi[k] - nodes_[0].lo[k]) * (nodes_[0].hi[k] - nodes_[0].lo[k]);
      diagonal_ = std::sqrt(d2);
    }
    margin_ = 1e-9 * diagonal_ + 16 * DBL_EPSILON * max_abs_;
  }

  bool empty() const { return nodes_.empty(); }
  const Node& root() const { return nodes_[0]; }
  double diagonal() const { return diagonal_; }
  double max_abs() const { return max_abs_; }  // the largest |coordinate| of a face corner

  // visit(face) for every face whose closed box meets the closed box [lo, hi]; visit returns
  // false to stop. Returns false when stopped.
  template <class Visit>
  bool query_box(const double lo[3], const double hi[3], Visit&& visit) const {
    if (nodes_.empty()) return true;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::uint32_t index = stack[--top];
      const Node& n = nodes_[index];
      if (!overlap(n.lo, n.hi, lo, hi)) continue;
      if (n.right == 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
          const std::uint32_t f = order_[k];
          if (overlap(&boxes_[6 * f], &boxes_[6 * f + 3], lo, hi) && !visit(f)) return false;
        }
        continue;
      }
      stack[top++] = n.right;
      stack[top++] = index + 1;
    }
    return true;
  }

  // visit(face) for every face whose padded box the segment [a, b] may meet (a superset).
  template <class Visit>
  bool query_segment(const double a[3], const double b[3], Visit&& visit) const {
    if (nodes_.empty()) return true;
    const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    auto hits = [&](const double* lo, const double* hi) {
      double t0 = 0, t1 = 1;
      for (int k = 0; k < 3; ++k) {
        const double l = lo[k] - margin_, h = hi[k] + margin_;
        if (d[k] == 0) {
          if (a[k] < l || a[k] > h) return false;
          continue;
        }
        double u = (l - a[k]) / d[k], v = (h - a[k]) / d[k];
        if (u > v) std::swap(u, v);
        t0 = std::max(t0, u);
        t1 = std::min(t1, v);
        if (t0 > t1) return false;
      }
      return true;
    };
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::uint32_t index = stack[--top];
      const Node& n = nodes_[index];
      if (!hits(n.lo, n.hi)) continue;
      if (n.right == 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
          const std::uint32_t f = order_[k];
          if (hits(&boxes_[6 * f], &boxes_[6 * f + 3]) && !visit(f)) return false;
        }
        continue;
      }
      stack[top++] = n.right;
      stack[top++] = index + 1;
    }
    return true;
  }

 private:
  static bool overlap(const double* alo, const double* ahi, const double* blo, const double* bhi) {
    return alo[0] <= bhi[0] && blo[0] <= ahi[0] && alo[1] <= bhi[1] && blo[1] <= ahi[1] &&
           alo[2] <= bhi[2] && blo[2] <= ahi[2];
  }

  std::uint32_t build(std::uint32_t first, std::uint32_t last) {
    const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Node n;
    n.first = first;
    n.count = last - first;
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = INFINITY;
      n.hi[k] = -INFINITY;
    }
    for (std::uint32_t i = first; i < last; ++i)
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = std::min(n.lo[k], boxes_[6 * order_[i] + k]);
        n.hi[k] = std::max(n.hi[k], boxes_[6 * order_[i] + 3 + k]);
      }
    if (last - first > 4) {
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (n.hi[k] - n.lo[k] > n.hi[axis] - n.lo[axis]) axis = k;
      const std::uint32_t mid = first + (last - first) / 2;
      auto centre = [&](std::uint32_t f) { return boxes_[6 * f + axis] + boxes_[6 * f + 3 + axis]; };
      std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + last,
                       [&](std::uint32_t x, std::uint32_t y) {
                         const double cx = centre(x), cy = centre(y);
                         return cx != cy ? cx < cy : x < y;
                       });
      build(first, mid);
      n.right = build(mid, last);
    }
    nodes_[index] = n;
    return index;
  }

  const double* positions_;
  const std::uint32_t* triangles_;
  std::vector<std::uint32_t> order_;
  std::vector<double> boxes_;  // lo xyz, hi xyz per face
  std::vector<Node> nodes_;
  double max_abs_ = 0, diagonal_ = 0, margin_ = 0;
};

// An undirected edge of a mesh and a face that has it.
struct EdgeFace {
  std::uint32_t lo, hi, face;
};
bool edge_less(const EdgeFace& x, const EdgeFace& y) {
  return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
}

// Every directed edge (i, j) matched by as many (j, i): the mesh bounds a solid, and the winding
// number is an integer off its surface (0 outside its box).
bool is_closed(const RawMesh& m) {
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(m.triangles.size());
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t i = m.triangles[3 * f + c], j = m.triangles[3 * f + (c + 1) % 3];
      if (i != j) keyed.emplace_back(std::min(i, j) << 32 | std::max(i, j), i < j ? 1 : -1);
    }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t k = 0; k < keyed.size();) {
    long balance = 0;
    std::size_t end = k;
    for (; end < keyed.size() && keyed[end].first == keyed[k].first; ++end) balance += keyed[end].second;
    if (balance != 0) return false;
    k = end;
  }
  return true;
}

struct Mesh {
  const double* positions = nullptr;
  const std::uint32_t* triangles = nullptr;
  std::size_t vertex_count = 0, face_count = 0;
  std::vector<std::uint8_t> degenerate;  // corners collinear: the face bounds nothing
  std::vector<EdgeFace> edge_faces;      // sorted
  bool closed = false;                   // every directed edge matched by its reverse
  FaceHierarchy hierarchy;

  explicit Mesh(const RawMesh& m)
      : positions(m.positions.data()),
        triangles(m.triangles.data()),
        vertex_count(m.vertex_count()),
        face_count(m.face_count()),
        hierarchy(m.positions.data(), m.triangles.data(), m.face_count()) {
    degenerate.resize(face_count);
    edge_faces.reserve(3 * face_count);
    for (std::size_t f = 0; f < face_count; ++f) {
      const std::uint32_t* t = triangles + 3 * f;
      degenerate[f] = collinear3d(p(t[0]), p(t[1]), p(t[2])) ? 1 : 0;
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t i = t[c], j = t[(c + 1) % 3];
        if (i != j)
          edge_faces.push_back({std::min(i, j), std::max(i, j), static_cast<std::uint32_t>(f)});
      }
    }
    std::sort(edge_faces.begin(), edge_faces.end(), edge_less);
    closed = is_closed(m);
  }

  const double* p(std::uint32_t v) const { return positions + 3 * static_cast<std::size_t>(v); }
  const std::uint32_t* face(std::uint32_t f) const { return triangles + 3 * static_cast<std::size_t>(f); }
  bool has_directed(std::uint32_t f, std::uint32_t i, std::uint32_t j) const {
    const std::uint32_t* t = face(f);
    for (int c = 0; c < 3; ++c)
      if (t[c] == i && t[(c + 1) % 3] == j) return true;
    return false;
  }
  // Sign of x against the oriented plane of face f: +1 outside, -1 inside, 0 on it.
  int side(std::uint32_t f, const double x[3]) const {
    const std::uint32_t* t = face(f);
    return orient3d(p(t[0]), p(t[1]), p(t[2]), x);
  }
};

void validate(const RawMesh& m, const char* name) {
  if (m.positions.size() % 3 || m.triangles.size() % 3)
    throw InputError(std::string("check_enclosure: ") + name +
                     " mesh has a position or index array whose size is not a multiple of 3");
  for (double x : m.positions)
    if (!std::isfinite(x))
      throw InputError(std::string("check_enclosure: ") + name +
                       " mesh has a coordinate that is not finite; fix or drop that vertex");
  const std::size_t nv = m.vertex_count();
  for (std::uint32_t i : m.triangles)
    if (i >= nv)
      throw InputError(std::string("check_enclosure: ") + name + " mesh has vertex index " +
                       std::to_string(i) + " but only " + std::to_string(nv) + " vertices");
}

// ---- exact local tests ---------------------------------------------------------------------

// Is X (in face f's plane) in the closed triangle f? strict: in its relative interior.
bool in_closed_face(const Mesh& m, std::uint32_t f, const double* v, const double* r,
                    bool* strict = nullptr) {
  const std::uint32_t* t = m.face(f);
  const double *A = m.p(t[0]), *B = m.p(t[1]), *C = m.p(t[2]);
  // A coordinate plane onto which the face projects one-to-one (exists: f is not degenerate).
  int axis = -1, orientation = 0;
  {
    const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]};
    const double w[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    const double n[3] = {std::fabs(u[1] * w[2] - u[2] * w[1]), std::fabs(u[2] * w[0] - u[0] * w[2]),
                         std::fabs(u[0] * w[1] - u[1] * w[0])};
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int x, int y) { return n[x] > n[y]; });
    for (int k : order)
      if ((orientation = orient2d_projected(A, B, C, k)) != 0) {
        axis = k;
        break;
      }
  }
  if (axis < 0) return false;
  const double* e[4] = {A, B, C, A};
  bool all_strict = true;
  for (int k = 0; k < 3; ++k) {
    int s = orient2d_projected(e[k], e[k + 1], v, axis);
    if (s == 0 && r) s = orient2d_projected(e[k], e[k + 1], r, axis);
    if (s * orientation < 0) return false;
    if (s == 0) all_strict = false;
  }
  if (strict) *strict = all_strict;
  return true;
}

struct Classification {
  bool resolved = true;
  bool on_surface = false;
  int winding = 0;  // exact, when resolved and not on the surface
};

// The side of X = v + ε(r − v) (or of v itself, r null) against closed mesh m, exactly: on the
// surface, or its winding number as the signed count of crossings of the segment from X to a
// point F just outside the box of all faces in a random direction (every sign exact; a new
// direction when the segment grazes an edge or lies in a face's plane).
Classification classify(const Mesh& m, const double* v, const double* r, std::uint64_t seed) {
  Classification out;
  bool on = false;
  m.hierarchy.query_box(v, v, [&](std::uint32_t f) {
    if (m.degenerate[f]) return true;
    if (m.side(f, v) != 0 || (r && m.side(f, r) != 0)) return true;
    if (in_closed_face(m, f, v, r)) on = true;
    return !on;
  });
  if (on) {
    out.on_surface = true;
    return out;
  }
  if (m.hierarchy.empty() || m.hierarchy.diagonal() == 0) return out;  // winding 0
  const FaceHierarchy::Node& root = m.hierarchy.root();
  for (int k = 0; k < 3; ++k)  // outside the box of every face: winding 0, and so is X
    if (v[k] < root.lo[k] || v[k] > root.hi[k]) return out;
  std::uint64_t state = seed * 0x2545F4914F6CDD1Dull + 0x1234567ull;
  for (int attempt = 0; attempt < 32; ++attempt) {
    double dir[3], len2;
    do {
      for (double& x : dir) x = 2 * uniform01(state) - 1;
      len2 = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
    } while (len2 < 0.01 || len2 > 1);
    const double len = std::sqrt(len2);
    for (double& x : dir) x /= len;
    // F: just beyond where the ray leaves the box (a short segment visits few nodes), and
    // strictly outside it, so that no face contains F and F's winding number is 0.
    double exit = INFINITY;
    for (int k = 0; k < 3; ++k)
      if (dir[k] != 0) exit = std::min(exit, ((dir[k] > 0 ? root.hi[k] : root.lo[k]) - v[k]) / dir[k]);
    double F[3];
    for (double pad = 1e-3 * m.hierarchy.diagonal();; pad *= 2) {
      bool beyond = false;
      for (int k = 0; k < 3; ++k) {
        F[k] = v[k] + (exit + pad) * dir[k];
        beyond = beyond || F[k] < root.lo[k] || F[k] > root.hi[k];
      }
      if (beyond) break;
    }
    bool graze = false;
    int winding = 0;
    m.hierarchy.query_segment(v, F, [&](std::uint32_t f) {
      if (m.degenerate[f]) return true;
      int s = m.side(f, v);
      if (s == 0 && r) s = m.side(f, r);
      const int sF = m.side(f, F);
      if (s == 0) {  // X in the plane, not on the face: only a segment in the plane can touch
        graze = sF == 0;
        return !graze;
      }
      if (sF == 0 || sF == s) return true;  // F is outside every face's box: not on f
      const std::uint32_t* t = m.face(f);
      const double* e[4] = {m.p(t[0]), m.p(t[1]), m.p(t[2]), m.p(t[0])};
      int pos = 0, neg = 0, zero = 0;
      for (int k = 0; k < 3; ++k) {
        int g = orient3d(v, F, e[k], e[k + 1]);
        if (g == 0 && r) g = orient3d(r, F, e[k], e[k + 1]);
        (g > 0 ? pos : g < 0 ? neg : zero)++;
      }
      if (pos && neg) return true;  // the line misses the triangle
      if (zero) {
        graze = true;
        return false;
      }
      winding += s < 0 ? 1 : -1;  // leaving through f from its inner side: X is one deeper
      return true;
    });
    if (!graze) {
      out.winding = winding;
      return out;
    }
  }
  out.resolved = false;
  return out;
}

enum class Want { kOutside, kInside };  // the side of m whose strict points an edge must not reach

bool strictly(const Classification& c, Want want) {
  if (!c.resolved || c.on_surface) return false;
  return want == Want::kOutside ? c.winding <= 0 : c.winding >= 1;
}

// Where a vertex of one mesh touches the other: kNone, the one face in whose relative interior
// it lies, or kBoundary (on an edge or corner of the other mesh, or on several faces).
constexpr std::int32_t kNone = -1, kBoundary = -2;

std::int32_t contact(const Mesh& m, const double* v) {
  std::int32_t found = kNone;
  m.hierarchy.query_box(v, v, [&](std::uint32_t f) {
    if (m.degenerate[f] || m.side(f, v) != 0) return true;
    bool strict = false;
    if (!in_closed_face(m, f, v, nullptr, &strict)) return true;
    if (found == kNone && strict) {
      found = static_cast<std::int32_t>(f);
      return true;
    }
    found = kBoundary;
    return false;
  });
  return found;
}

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
    const std::uint32_t* tg = m.face(other);
    std::uint32_t d = tg[0];
    for (int c = 0; c < 3; ++c)
      if (tg[c] != a && tg[c] != b) d = tg[c];
    const int bend = m.side(f, m.p(d));  // < 0 convex, > 0 reflex, 0 flat (or folded)
    if (bend == 0) {
      const std::uint32_t* tf = m.face(f);
      std::uint32_t c = tf[0];
      for (int k = 0; k < 3; ++k)
        if (tf[k] != a && tf[k] != b) c = tf[k];
      bool opposite = false;
      for (int axis = 0; axis < 3 && !opposite; ++axis) {
        const int sc = orient2d_projected(m.p(a), m.p(b), m.p(c), axis);
        if (sc == 0) continue;
        opposite = sc * orient2d_projected(m.p(a), m.p(b), m.p(d), axis) < 0;
        break;
      }
      if (!opposite) {  // folded: the two faces lie on each other
        ++out.unresolved;
        return true;
      }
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

std::vector<std::pair<std::uint32_t, std::uint32_t>> unique_edges(const RawMesh& m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * m.face_count());
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t i = m.triangles[3 * f + c], j = m.triangles[3 * f + (c + 1) % 3];
      if (i != j) edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Part (b) or (c): the edges of `e` against mesh m, by the local tests.
struct EdgePart {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // sorted, distinct
  std::vector<EdgeResult> results;                              // per edge
};

EdgePart test_edges(const RawMesh& e, const std::vector<std::int32_t>& contacts, const Mesh& m,
                    Want want, const NestingOptions& options) {
  EdgePart part;
  part.edges = unique_edges(e);
  const auto& edges = part.edges;
  part.results.resize(edges.size());
  parallel_for(edges.size(), thread_count(options.threads, edges.size(), 512), [&](std::size_t i) {
    const auto [a, b] = edges[i];
    part.results[i] = test_edge(m, &e.positions[3 * static_cast<std::size_t>(a)],
                                &e.positions[3 * static_cast<std::size_t>(b)], contacts[a],
                                contacts[b], want, options.seed + i);
  });
  return part;
}

// The counts and the first offender of a part, in edge order.
void reduce_edges(const EdgePart& part, std::size_t& tested, std::size_t& crossing,
                  NestingReport::Edge& first, std::size_t& unresolved) {
  tested = part.edges.size();
  for (std::size_t i = 0; i < part.edges.size(); ++i) {
    unresolved += static_cast<std::size_t>(part.results[i].unresolved);
    if (!part.results[i].crossing) continue;
    if (crossing++ == 0) first = {part.edges[i].first, part.edges[i].second, part.results[i].face};
  }
}

std::size_t flagged(const EdgePart& part) {
  std::size_t n = 0;
  for (const EdgeResult& r : part.results) n += r.crossing ? 1 : 0;
  return n;
}

std::vector<std::int32_t> contacts_with(const RawMesh& of, const Mesh& m, unsigned threads) {
  std::vector<std::int32_t> c(of.vertex_count(), kNone);
  parallel_for(c.size(), thread_count(threads, c.size(), 2048),
               [&](std::size_t v) { c[v] = contact(m, &of.positions[3 * v]); });
  return c;
}

// Squared distance from q to triangle (A, B, C), computed relative to q (Ericson, Real-Time
// Collision Detection, §5.1.5).
double distance2_to_triangle(const double* Ap, const double* Bp, const double* Cp, const double* q) {
  const double a[3] = {Ap[0] - q[0], Ap[1] - q[1], Ap[2] - q[2]};
  const double b[3] = {Bp[0] - q[0], Bp[1] - q[1], Bp[2] - q[2]};
  const double c[3] = {Cp[0] - q[0], Cp[1] - q[1], Cp[2] - q[2]};
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  auto at = [&](double v, double w) {  // |a + v(b - a) + w(c - a)|^2
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = a[k] + v * (b[k] - a[k]) + w * (c[k] - a[k]);
      s += x * x;
    }
    return s;
  };
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double ap[3] = {-a[0], -a[1], -a[2]};
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return at(0, 0);
  const double bp[3] = {-b[0], -b[1], -b[2]};
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);
  const double cp[3] = {-c[0], -c[1], -c[2]};
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denom = 1 / (va + vb + vc);
  return at(vb * denom, vc * denom);
}

// Is the sample q, computed on the face (A, B, C) of the other mesh with rounding error below
// `tolerance`, within that rounding of m's surface? For a face of m in the plane of (A, B, C)
// (exactly: orient3d == 0 at A, B and C, so the exact sample is in that plane) only the
// in-plane distance matters: q's projection must be inside the face or within the tolerance of
// it, measured per edge in a coordinate plane, which stays well conditioned for slivers, where a
// 3D point-to-plane distance would not. Other faces: the distance from q to the triangle.
bool within_rounding(const Mesh& m, const double* q, double tolerance, const double* A,
                     const double* B, const double* C) {
  const double lo[3] = {q[0] - tolerance, q[1] - tolerance, q[2] - tolerance};
  const double hi[3] = {q[0] + tolerance, q[1] + tolerance, q[2] + tolerance};
  bool found = false;
  m.hierarchy.query_box(lo, hi, [&](std::uint32_t f) {
    if (m.degenerate[f]) return true;
    const std::uint32_t* t = m.face(f);
    const double *P = m.p(t[0]), *Q = m.p(t[1]), *R = m.p(t[2]);
    if (m.side(f, A) == 0 && m.side(f, B) == 0 && m.side(f, C) == 0) {
      const double u[3] = {Q[0] - P[0], Q[1] - P[1], Q[2] - P[2]};
      const double w[3] = {R[0] - P[0], R[1] - P[1], R[2] - P[2]};
      const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(n[k]) > std::fabs(n[axis])) axis = k;
      const int x = (axis + 1) % 3, y = (axis + 2) % 3;
      const double sign = n[axis] > 0 ? 1 : -1;
      const double* e[4] = {P, Q, R, P};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const double d0x = e[k][x] - q[x], d0y = e[k][y] - q[y];
        const double d1x = e[k + 1][x] - q[x], d1y = e[k + 1][y] - q[y];
        const double cross = sign * (d0x * d1y - d0y * d1x);  // > 0: q on the inner side
        inside = cross >= -tolerance * std::hypot(d1x - d0x, d1y - d0y);
      }
      found = inside;
    } else {
      found = distance2_to_triangle(P, Q, R, q) <= tolerance * tolerance;
    }
    return !found;
  });
  return found;
}


// ---- self-intersecting meshes: winding numbers along an edge -------------------------------
//
// For an embedded surface the local tests above decide exactly whether an edge reaches the
// wanted side. A self-intersecting surface can be crossed from winding 2 to winding 1, still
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
    if (distance2_to_triangle(m.p(t[0]), m.p(t[1]), m.p(t[2]), x) <= 4 * h * h) near = true;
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
  auto apex = [&](std::uint32_t face) {
    const std::uint32_t* t = own.face(face);
    for (int c = 0; c < 3; ++c)
      if (t[c] != ia && t[c] != ib) return t[c];
    return t[0];
  };
  const std::uint32_t cf = apex(f), cg = apex(g);
  const int bend = own.side(f, own.p(cg));  // < 0 convex, > 0 reflex, 0 flat or folded
  if (bend == 0 && own.side(g, own.p(cf)) == 0) {
    bool opposite = false;
    for (int axis = 0; axis < 3 && !opposite; ++axis) {
      const int sc = orient2d_projected(own.p(ia), own.p(ib), own.p(cf), axis);
      if (sc == 0) continue;
      opposite = sc * orient2d_projected(own.p(ia), own.p(ib), own.p(cg), axis) < 0;
      break;
    }
    if (!opposite) return false;  // folded
  }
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
    room2 = std::min(room2, distance2_to_triangle(own.p(t[0]), own.p(t[1]), own.p(t[2]), x));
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

// Judges the edges of `part` that the local tests flagged again by judge_by_winding.
std::size_t judge_flagged(EdgePart& part, const RawMesh& e, const Mesh& m, Want want,
                          const NestingOptions& options, const Mesh* own) {
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < part.results.size(); ++i)
    if (part.results[i].crossing) which.push_back(i);
  parallel_for(which.size(), thread_count(options.threads, which.size(), 16), [&](std::size_t k) {
    const std::size_t i = which[k];
    const auto [a, b] = part.edges[i];
    part.results[i] = judge_by_winding(m, &e.positions[3 * static_cast<std::size_t>(a)],
                                       &e.positions[3 * static_cast<std::size_t>(b)], want,
                                       options.seed + i, own, a, b);
  });
  return which.size();
}

bool self_intersects(const RawMesh& m, NestingOptions::SelfIntersection mode) {
  if (mode == NestingOptions::SelfIntersection::kEmbedded) return false;
  if (mode == NestingOptions::SelfIntersection::kSelfIntersecting) return true;
  return !find_self_intersections(m.positions.data(), m.vertex_count(), m.triangles.data(),
                                  m.face_count(), 1)
              .empty();
}

}  // namespace

NestingReport check_enclosure(const RawMesh& outer_mesh, const RawMesh& inner_mesh,
                              const NestingOptions& options) {
  validate(outer_mesh, "outer");
  validate(inner_mesh, "inner");
  NestingReport report;
  const Mesh outer(outer_mesh);
  report.outer_closed = outer.closed;
  const std::size_t inner_vertices = inner_mesh.vertex_count();
  const std::size_t inner_faces = inner_mesh.face_count();
  const bool want_inner_contacts = options.test_vertices || options.test_inner_edges;
  const std::vector<std::int32_t> inner_contacts =
      want_inner_contacts ? contacts_with(inner_mesh, outer, options.threads)
                          : std::vector<std::int32_t>(inner_vertices, kNone);

  // ---- (a) points ----
  const int per_face = (options.test_face_centroids ? 1 : 0) + std::max(0, options.samples_per_face);
  const std::size_t vertex_points = options.test_vertices ? inner_vertices : 0;
  const std::size_t n_points = vertex_points + inner_faces * static_cast<std::size_t>(per_face);
  std::vector<double> points(3 * n_points);
  std::vector<double> tolerance(n_points, 0.0);  // rounding of a sample's construction
  if (options.test_vertices)
    std::copy(inner_mesh.positions.begin(), inner_mesh.positions.end(), points.begin());
  for (std::size_t f = 0; f < inner_faces && per_face > 0; ++f) {
    const double* A = &inner_mesh.positions[3 * static_cast<std::size_t>(inner_mesh.triangles[3 * f])];
    const double* B = &inner_mesh.positions[3 * static_cast<std::size_t>(inner_mesh.triangles[3 * f + 1])];
    const double* C = &inner_mesh.positions[3 * static_cast<std::size_t>(inner_mesh.triangles[3 * f + 2])];
    double size = 0, magnitude = 0;
    for (int k = 0; k < 3; ++k) {
      size = std::max({size, std::fabs(B[k] - A[k]), std::fabs(C[k] - A[k])});
      magnitude = std::max({magnitude, std::fabs(A[k]), std::fabs(B[k]), std::fabs(C[k])});
    }
    std::uint64_t state = options.seed ^ (0xD1B54A32D192ED03ull * (f + 1));
    for (int s = 0; s < per_face; ++s) {
      double beta = 1.0 / 3, gamma = 1.0 / 3;
      if (s > 0 || !options.test_face_centroids) {  // uniform on the triangle
        const double r1 = std::sqrt(uniform01(state)), r2 = uniform01(state);
        beta = r1 * (1 - r2);
        gamma = r1 * r2;
      }
      const std::size_t i = vertex_points + f * static_cast<std::size_t>(per_face) + static_cast<std::size_t>(s);
      for (int k = 0; k < 3; ++k)
        points[3 * i + k] = A[k] + (beta * (B[k] - A[k]) + gamma * (C[k] - A[k]));
      // Rounding of the sample's construction, and of the distance to a long sliver of outer
      // (whose projection loses ~eps x its length / width): a sample that far from outer's surface
      // counts as on it. 1e-9 of the inner face's size is far below any violation that matters
      // (the vertices and every edge crossing are decided exactly), far above rounding.
      tolerance[i] = std::max(16 * DBL_EPSILON * (magnitude + size), 1e-9 * size);
    }
  }
  std::vector<double> winding(n_points, 0.0);
  std::vector<std::uint8_t> near(n_points, 1);  // exact winding numbers: every point "near"
  const bool exact_winding = outer.closed && options.winding != NestingOptions::Winding::kGeneralized;
  report.exact_winding = exact_winding;
  if (!exact_winding) {
    WindingNumberOptions wopt;
    wopt.threads = options.threads;
    winding_numbers(outer_mesh.positions.data(), outer_mesh.triangles.data(), outer.face_count,
                    points.data(), n_points, winding.data(), near.data(), wopt);
  }
  // Per point: 0 inside, 1 outside, 2 on the surface; 3 bit: decided exactly; unresolved bit.
  enum : std::uint8_t { kInside = 0, kOutside = 1, kOn = 2, kExact = 4, kUnresolved = 8 };
  std::vector<std::uint8_t> verdict(n_points);
  std::vector<double> used(n_points);  // the winding number the verdict rests on
  parallel_for(n_points, thread_count(options.threads, n_points, 1024), [&](std::size_t i) {
    const double* q = &points[3 * i];
    const bool is_vertex = i < vertex_points;
    std::uint8_t v = 0;
    double w = winding[i];
    if (is_vertex && inner_contacts[i] != kNone) {
      v = kOn;
    } else if (near[i] && outer.closed) {
      const Classification c = classify(outer, q, nullptr, options.seed + i);
      if (!c.resolved) {
        v = kUnresolved | (w >= 0.5 ? kInside : kOutside);
      } else if (c.on_surface) {
        v = kOn | kExact;
      } else {
        w = c.winding;
        v = kExact | (w >= 0.5 ? kInside : kOutside);
      }
    } else if (near[i] && contact(outer, q) != kNone) {  // an open outer
      v = kOn | kExact;
    } else {
      v = w >= 0.5 ? kInside : kOutside;
    }
    if ((v & 3) == kOutside && !is_vertex) {  // outside by less than its own rounding?
      const std::uint32_t* t =
          &inner_mesh.triangles[3 * ((i - vertex_points) / static_cast<std::size_t>(per_face))];
      if (within_rounding(outer, q, tolerance[i], &inner_mesh.positions[3 * std::size_t{t[0]}],
                          &inner_mesh.positions[3 * std::size_t{t[1]}],
                          &inner_mesh.positions[3 * std::size_t{t[2]}]))
        v = static_cast<std::uint8_t>((v & ~3) | kOn);
    }
    if ((v & 3) == kOn) w = 0.5;
    verdict[i] = v;
    used[i] = w;
  });
  report.points_tested = n_points;
    for (std::size_t i = 0; i < n_points; ++i) {
    const std::uint8_t v = verdict[i];
    report.min_winding = std::min(report.min_winding, used[i]);
    if (v & kExact) ++report.points_exact;
    if (v & kUnresolved) ++report.unresolved;
    if ((v & 3) == kOn) ++report.points_on_surface;
    if ((v & 3) != kOutside) continue;
    if (report.points_outside++ > 0) continue;
    NestingReport::Point& first = report.first_outside;
    if (i < vertex_points) {
      first.vertex = static_cast<std::int64_t>(i);
    } else {
      first.face = static_cast<std::int64_t>((i - vertex_points) / static_cast<std::size_t>(per_face));
      first.sample = static_cast<int>((i - vertex_points) % static_cast<std::size_t>(per_face)) +
                     (options.test_face_centroids ? 0 : 1);
    }
    for (int k = 0; k < 3; ++k) first.position[k] = points[3 * i + k];
    first.winding = used[i];
  }
  points.clear();
  points.shrink_to_fit();

  // ---- (b) edges of inner against outer ----
  // A self-intersecting outer is asked for (options.self_intersection) only when the local tests
  // flag an edge, so an embedded pair that is nested costs nothing more.
  int outer_self = -1;  // unknown
  auto outer_intersects = [&] {
    if (outer_self < 0) outer_self = self_intersects(outer_mesh, options.self_intersection) ? 1 : 0;
    return outer_self == 1;
  };
  if (options.test_inner_edges) {
    EdgePart part = test_edges(inner_mesh, inner_contacts, outer, Want::kOutside, options);
    if (outer.closed && flagged(part) > 0 && outer_intersects())
      report.edges_rejudged = judge_flagged(part, inner_mesh, outer, Want::kOutside, options, nullptr);
    reduce_edges(part, report.edges_tested, report.edges_crossing, report.first_crossing,
                 report.unresolved);
  }

  // ---- (c) edges of outer against inner ----
  if (options.test_outer_edges) {
    const Mesh inner(inner_mesh);
    report.inner_closed = inner.closed;
    const auto outer_contacts = contacts_with(outer_mesh, inner, options.threads);
    EdgePart part = test_edges(outer_mesh, outer_contacts, inner, Want::kInside, options);
    if (inner.closed && flagged(part) > 0) {
      const bool own = outer.closed && outer_intersects();
      report.inner_self_intersecting = self_intersects(inner_mesh, options.self_intersection);
      if (own || report.inner_self_intersecting)
        report.outer_edges_rejudged =
            judge_flagged(part, outer_mesh, inner, Want::kInside, options, own ? &outer : nullptr);
    }
    reduce_edges(part, report.outer_edges_tested, report.outer_edges_crossing,
                 report.first_outer_crossing, report.unresolved);
  } else {
    report.inner_closed = is_closed(inner_mesh);
  }
  report.outer_self_intersecting = outer_self == 1;
  return report;
}

std::string NestingReport::message() const {
  char buf[512];
  if (nested()) {
    std::snprintf(buf, sizeof buf,
                  "nested: %zu points (%zu on the surface, %zu decided exactly), min winding "
                  "%.6g; %zu inner edges and %zu outer edges, none crossing%s",
                  points_tested, points_on_surface, points_exact, min_winding, edges_tested,
                  outer_edges_tested, unresolved ? " (some decisions conservative)" : "");
    return buf;
  }
  std::string what;
  if (points_outside) {
    const Point& p = first_outside;
    if (p.vertex >= 0)
      std::snprintf(buf, sizeof buf, "inner vertex %lld", static_cast<long long>(p.vertex));
    else if (p.sample == 0)
      std::snprintf(buf, sizeof buf, "the centroid of inner face %lld", static_cast<long long>(p.face));
    else
      std::snprintf(buf, sizeof buf, "sample %d of inner face %lld", p.sample,
                    static_cast<long long>(p.face));
    what = buf;
    std::snprintf(buf, sizeof buf, " at (%.17g, %.17g, %.17g) is outside (winding %.6g)",
                  p.position[0], p.position[1], p.position[2], p.winding);
    what += buf;
  } else if (edges_crossing) {
    std::snprintf(buf, sizeof buf, "inner edge %lld-%lld leaves the outer mesh (through face %lld)",
                  static_cast<long long>(first_crossing.a), static_cast<long long>(first_crossing.b),
                  static_cast<long long>(first_crossing.face));
    what = buf;
  } else {
    std::snprintf(buf, sizeof buf,
                  "outer edge %lld-%lld enters the inner mesh (through face %lld)",
                  static_cast<long long>(first_outer_crossing.a),
                  static_cast<long long>(first_outer_crossing.b),
                  static_cast<long long>(first_outer_crossing.face));
    what = buf;
  }
  std::snprintf(buf, sizeof buf,
                "not nested: %s; %zu of %zu points outside, %zu of %zu inner edges and %zu of "
                "%zu outer edges crossing",
                what.c_str(), points_outside, points_tested, edges_crossing, edges_tested,
                outer_edges_crossing, outer_edges_tested);
  return buf;
}

}  // namespace silclip
