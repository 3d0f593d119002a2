// Tests of the built-in procedural models: exact sizes, closed oriented 2-manifolds of the right
// genus, no degenerate faces, no self-intersections (a broad phase on a uniform grid, then an exact-
// enough separating-axis triangle test), and the knot's tube radius measured against the knot's
// own thickness.
#include "mesh/builtin_models.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace {

using silclip::RawMesh;

using V3 = glm::dvec3;  // GLM's vector algebra (a project dependency)
using glm::cross;
using glm::dot;
double norm(V3 a) { return glm::length(a); }

V3 position(const RawMesh& m, std::uint32_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}
V3 corner(const RawMesh& m, std::size_t f, int k) { return position(m, m.triangles[3 * f + k]); }

// Built once per test program: the two big models take a few tenths of a second each.
struct Built {
  RawMesh mesh;
  double build_s;
};
Built build(RawMesh (*make)()) {
  const auto t0 = std::chrono::steady_clock::now();
  RawMesh m = make();
  return {std::move(m), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}
const Built& knot() {
  static const Built b = build([] { return silclip::make_torus_knot(); });
  return b;
}
const Built& holes3() {
  static const Built b = build([] { return silclip::make_holes3(); });
  return b;
}
const Built& sphere() {
  static const Built b = build([] { return silclip::make_icosphere(); });
  return b;
}

// ---------------------------------------------------------------------------------------------
// Topology.

// "" when every undirected edge is used by exactly two faces, once in each direction (closed,
// edge-manifold, consistently oriented), every vertex's faces form one fan (vertex-manifold), every
// vertex is used, the surface is connected and no two vertices share a position; else what failed.
std::string closed_manifold_problem(const RawMesh& m) {
  const std::size_t nv = m.vertex_count(), nf = m.face_count();
  for (std::uint32_t v : m.triangles)
    if (v >= nv) return "index out of range";
  // Directed edges a->b as a << 32 | b: unique, and each one's reverse present.
  std::vector<std::uint64_t> directed(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = m.triangles[3 * f + k], b = m.triangles[3 * f + (k + 1) % 3];
      if (a == b) return "face " + std::to_string(f) + " repeats a vertex";
      directed[3 * f + k] = a << 32 | b;
    }
  std::sort(directed.begin(), directed.end());
  for (std::size_t i = 0; i + 1 < directed.size(); ++i)
    if (directed[i] == directed[i + 1]) return "a directed edge is used twice (non-manifold or flipped)";
  for (std::uint64_t e : directed)
    if (!std::binary_search(directed.begin(), directed.end(), (e & 0xffffffffu) << 32 | e >> 32))
      return "an edge has one face only (boundary) or two faces in the same direction";
  // Vertex fans: for each corner (v; next a, previous b) the fan goes a -> b about v. With the
  // edges manifold, that is a permutation of v's neighbours; the vertex is manifold when it is a
  // single cycle.
  struct Corner {
    std::uint32_t v, a, b;
  };
  std::vector<Corner> corners(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      corners[3 * f + k] = {m.triangles[3 * f + k], m.triangles[3 * f + (k + 1) % 3],
                            m.triangles[3 * f + (k + 2) % 3]};
  std::sort(corners.begin(), corners.end(),
            [](const Corner& p, const Corner& q) { return p.v != q.v ? p.v < q.v : p.a < q.a; });
  std::vector<char> used(nv, 0);
  for (std::size_t lo = 0; lo < corners.size();) {
    std::size_t hi = lo;
    while (hi < corners.size() && corners[hi].v == corners[lo].v) ++hi;
    used[corners[lo].v] = 1;
    std::size_t steps = 0;
    std::uint32_t a = corners[lo].a;
    do {
      const auto it = std::lower_bound(corners.begin() + lo, corners.begin() + hi, a,
                                       [](const Corner& c, std::uint32_t x) { return c.a < x; });
      if (it == corners.begin() + hi || it->a != a) return "broken fan";
      a = it->b;
      ++steps;
    } while (a != corners[lo].a && steps <= hi - lo);
    if (steps != hi - lo) return "vertex " + std::to_string(corners[lo].v) + " is not manifold (two fans)";
    lo = hi;
  }
  if (std::count(used.begin(), used.end(), 0) != 0) return "unused vertices";
  // Connected: union-find over the faces' edges.
  std::vector<std::uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t c = 0; c < 3 * nf; ++c)
    parent[find(m.triangles[c])] = find(m.triangles[c - c % 3 + (c + 1) % 3]);
  for (std::uint32_t v = 0; v < nv; ++v)
    if (find(v) != find(0)) return "more than one component";
  // No duplicated positions.
  std::vector<std::uint32_t> order(nv);
  std::iota(order.begin(), order.end(), 0u);
  const auto less = [&](std::uint32_t p, std::uint32_t q) {
    for (int k = 0; k < 3; ++k)
      if (m.positions[3 * p + k] != m.positions[3 * q + k]) return m.positions[3 * p + k] < m.positions[3 * q + k];
    return false;
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 0; i + 1 < nv; ++i)
    if (!less(order[i], order[i + 1])) return "two vertices at one position";
  return "";
}

// Genus of a closed connected orientable surface from its Euler characteristic V - E + F.
long genus(const RawMesh& m) {
  const long v = static_cast<long>(m.vertex_count()), f = static_cast<long>(m.face_count());
  const long e = 3 * f / 2;
  return (2 - (v - e + f)) / 2;
}

// ---------------------------------------------------------------------------------------------
// Geometry.

struct Figures {
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  double volume = 0, min_area = 1e300, mean_area = 0;
  double min_adjacent_normal_dot = 1;  // cosine of the sharpest fold between two faces of an edge
};

Figures figures(const RawMesh& m) {
  Figures r;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const V3 p = position(m, static_cast<std::uint32_t>(v));
    r.lo = {std::min(r.lo.x, p.x), std::min(r.lo.y, p.y), std::min(r.lo.z, p.z)};
    r.hi = {std::max(r.hi.x, p.x), std::max(r.hi.y, p.y), std::max(r.hi.z, p.z)};
  }
  const std::size_t nf = m.face_count();
  std::vector<V3> unit_normal(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const V3 a = corner(m, f, 0), b = corner(m, f, 1), c = corner(m, f, 2);
    const V3 n = cross(b - a, c - a);
    const double area = 0.5 * norm(n);
    r.min_area = std::min(r.min_area, area);
    r.mean_area += area / static_cast<double>(nf);
    r.volume += dot(a, cross(b, c)) / 6;  // signed tetrahedra from the origin
    unit_normal[f] = area > 0 ? (0.5 / area) * n : V3{0, 0, 0};
  }
  // Faces across each edge: pair the directed edge a->b with b->a.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edge_face(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = m.triangles[3 * f + k], b = m.triangles[3 * f + (k + 1) % 3];
      edge_face[3 * f + k] = {a << 32 | b, static_cast<std::uint32_t>(f)};
    }
  std::sort(edge_face.begin(), edge_face.end());
  for (const auto& [e, f] : edge_face) {
    const std::uint64_t rev = (e & 0xffffffffu) << 32 | e >> 32;
    if (rev < e) continue;
    const auto it = std::lower_bound(edge_face.begin(), edge_face.end(), std::make_pair(rev, 0u));
    if (it != edge_face.end() && it->first == rev)
      r.min_adjacent_normal_dot = std::min(r.min_adjacent_normal_dot, dot(unit_normal[f], unit_normal[it->second]));
  }
  return r;
}

void print_figures(const char* name, const RawMesh& m, const Figures& g, double build_s) {
  std::printf("[ figures  ] %s: %zu vertices, %zu faces, bbox [%.4f %.4f %.4f]..[%.4f %.4f %.4f], "
              "volume %.5f, min/mean face area %.4f, sharpest fold cos %.4f, build %.3f s\n",
              name, m.vertex_count(), m.face_count(), g.lo.x, g.lo.y, g.lo.z, g.hi.x, g.hi.y, g.hi.z,
              g.volume, g.min_area / g.mean_area, g.min_adjacent_normal_dot, build_s);
}

// Separating-axis test for two triangles: they are disjoint if their projections on some axis
// are apart. For two triangles in general position the candidates are the two normals and the 9
// edge-edge cross products; for coplanar ones (the flat tops of holes3), the in-plane edge normals,
// which are added for both. Projections must be apart by more than a rounding-sized tolerance to
// separate, so touching counts as intersecting and rounding can only err that way; the faces of
// a valid mesh that share no vertex are about an edge length apart, far beyond the tolerance.
bool triangles_intersect(const V3 p[3], const V3 q[3]) {
  const V3 ep[3] = {p[1] - p[0], p[2] - p[1], p[0] - p[2]}, eq[3] = {q[1] - q[0], q[2] - q[1], q[0] - q[2]};
  const V3 np = cross(ep[0], ep[1]), nq = cross(eq[0], eq[1]);
  V3 axes[17];
  int n = 0;
  axes[n++] = np;
  axes[n++] = nq;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) axes[n++] = cross(ep[i], eq[j]);
    axes[n++] = cross(np, ep[i]);
    axes[n++] = cross(nq, eq[i]);
  }
  double scale = 0;
  for (int k = 0; k < 3; ++k) scale = std::max({scale, norm(ep[k]), norm(eq[k]), norm(q[k] - p[0])});
  for (int a = 0; a < n; ++a) {
    const double len = norm(axes[a]);
    if (len <= 1e-14 * scale * scale * scale) continue;  // parallel edges: no axis
    double plo = 1e300, phi = -1e300, qlo = 1e300, qhi = -1e300;
    for (int k = 0; k < 3; ++k) {
      const double s = dot(axes[a], p[k]), t = dot(axes[a], q[k]);
      plo = std::min(plo, s), phi = std::max(phi, s), qlo = std::min(qlo, t), qhi = std::max(qhi, t);
    }
    const double tol = 1e-12 * len * scale;
    if (phi < qlo - tol || qhi < plo - tol) return false;
  }
  return true;
}

// Pairs of faces sharing no vertex that intersect. Broad phase: a uniform grid of cells as large
// as the largest face's bounding box, so each face covers at most 2 x 2 x 2 cells; (cell, face)
// entries are sorted, and a pair is tested only in the first cell its boxes share, so once.
struct SelfIntersection {
  std::size_t candidate_pairs = 0, tested_pairs = 0, intersecting_pairs = 0;
};
SelfIntersection self_intersections(const RawMesh& m) {
  const std::size_t nf = m.face_count();
  std::vector<double> box(6 * nf);
  double cell = 0;
  V3 lo{1e300, 1e300, 1e300};
  for (std::size_t f = 0; f < nf; ++f) {
    double* b = &box[6 * f];
    for (int k = 0; k < 3; ++k) b[k] = 1e300, b[3 + k] = -1e300;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        const double x = m.positions[3 * m.triangles[3 * f + c] + k];
        b[k] = std::min(b[k], x), b[3 + k] = std::max(b[3 + k], x);
      }
    for (int k = 0; k < 3; ++k) cell = std::max(cell, b[3 + k] - b[k]);
    lo = {std::min(lo.x, b[0]), std::min(lo.y, b[1]), std::min(lo.z, b[2])};
  }
  const double origin[3] = {lo.x, lo.y, lo.z};
  const auto cell_of = [&](double x, int k) { return static_cast<std::uint64_t>((x - origin[k]) / cell); };
  const auto key = [](std::uint64_t i, std::uint64_t j, std::uint64_t k) { return i | j << 21 | k << 42; };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  entries.reserve(4 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const double* b = &box[6 * f];
    for (std::uint64_t i = cell_of(b[0], 0); i <= cell_of(b[3], 0); ++i)
      for (std::uint64_t j = cell_of(b[1], 1); j <= cell_of(b[4], 1); ++j)
        for (std::uint64_t k = cell_of(b[2], 2); k <= cell_of(b[5], 2); ++k)
          entries.push_back({key(i, j, k), static_cast<std::uint32_t>(f)});
  }
  std::sort(entries.begin(), entries.end());
  SelfIntersection r;
  for (std::size_t lo_i = 0; lo_i < entries.size();) {
    std::size_t hi_i = lo_i;
    while (hi_i < entries.size() && entries[hi_i].first == entries[lo_i].first) ++hi_i;
    for (std::size_t s = lo_i; s < hi_i; ++s)
      for (std::size_t t = s + 1; t < hi_i; ++t) {
        const std::uint32_t f = entries[s].second, g = entries[t].second;
        const double *bf = &box[6 * f], *bg = &box[6 * g];
        bool overlap = true;
        std::uint64_t first[3];
        for (int k = 0; k < 3; ++k) {
          overlap = overlap && bf[k] <= bg[3 + k] && bg[k] <= bf[3 + k];
          first[k] = cell_of(std::max(bf[k], bg[k]), k);
        }
        if (!overlap || key(first[0], first[1], first[2]) != entries[lo_i].first) continue;
        ++r.candidate_pairs;
        bool share = false;
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 3; ++c) share = share || m.triangles[3 * f + a] == m.triangles[3 * g + c];
        if (share) continue;  // neighbours: their folds are bounded by min_adjacent_normal_dot
        ++r.tested_pairs;
        const V3 p[3] = {corner(m, f, 0), corner(m, f, 1), corner(m, f, 2)};
        const V3 q[3] = {corner(m, g, 0), corner(m, g, 1), corner(m, g, 2)};
        if (triangles_intersect(p, q)) ++r.intersecting_pairs;
      }
    lo_i = hi_i;
  }
  return r;
}

// The checks every model passes. `min_area_ratio`: the bound on min/mean face area, a few times
// below what the model measures, so that a genuinely degenerate face fails and a change of layout
// does not.
void expect_valid_solid(const char* name, const RawMesh& m, long expected_genus, double min_area_ratio,
                        double build_s) {
  EXPECT_EQ(closed_manifold_problem(m), "") << name;
  EXPECT_EQ(genus(m), expected_genus) << name;
  const Figures g = figures(m);
  EXPECT_GT(g.volume, 0) << name;
  EXPECT_GT(g.min_area / g.mean_area, min_area_ratio) << name;
  EXPECT_GT(g.min_adjacent_normal_dot, 0.5) << name << ": two neighbouring faces fold sharply";
  print_figures(name, m, g, build_s);
}

// The mesh has no intersecting face pairs, and the search tested some (its figures printed).
void expect_no_self_intersections(const char* name, const RawMesh& m) {
  const SelfIntersection r = self_intersections(m);
  std::printf("[ figures  ] %s: %zu broad-phase pairs, %zu tested, %zu intersecting\n", name, r.candidate_pairs,
              r.tested_pairs, r.intersecting_pairs);
  EXPECT_GT(r.tested_pairs, 0u);
  EXPECT_EQ(r.intersecting_pairs, 0u);
}

// ---------------------------------------------------------------------------------------------

// The checkers themselves catch what they are for.
TEST(BuiltinModels, CheckersCatchBrokenMeshes) {
  const RawMesh good = silclip::make_icosphere(1);
  ASSERT_EQ(closed_manifold_problem(good), "");
  RawMesh flipped = good;
  std::swap(flipped.triangles[0], flipped.triangles[1]);
  EXPECT_NE(closed_manifold_problem(flipped), "");
  RawMesh open = good;
  open.triangles.resize(open.triangles.size() - 3);
  EXPECT_NE(closed_manifold_problem(open), "");
  const std::uint32_t n = static_cast<std::uint32_t>(good.vertex_count());
  // A second sphere, the point reflection of the first through its vertex 0 (faces flipped back
  // outward), sharing that vertex: every edge is fine, but vertex 0 has two fans.
  RawMesh pinched = good;
  const V3 p0 = position(good, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    const V3 q = 2.0 * p0 - position(good, v);
    pinched.positions.insert(pinched.positions.end(), {q.x, q.y, q.z});
  }
  for (std::size_t f = 0; f < good.face_count(); ++f)
    for (int k : {0, 2, 1}) {
      const std::uint32_t v = good.triangles[3 * f + k];
      pinched.triangles.push_back(v == 0 ? 0 : v + n);
    }
  EXPECT_NE(closed_manifold_problem(pinched).find("not manifold"), std::string::npos);
  // Two translated copies: apart, two components; overlapping, intersecting faces.
  RawMesh two = good;
  for (std::uint32_t v = 0; v < n; ++v)
    two.positions.insert(two.positions.end(), {good.positions[3 * v] + 3, good.positions[3 * v + 1],
                                               good.positions[3 * v + 2]});
  for (std::uint32_t v : good.triangles) two.triangles.push_back(v + n);
  EXPECT_NE(closed_manifold_problem(two).find("component"), std::string::npos);
  EXPECT_EQ(self_intersections(two).intersecting_pairs, 0u);
  for (std::size_t v = n; v < two.vertex_count(); ++v) two.positions[3 * v] -= 2;
  EXPECT_GT(self_intersections(two).intersecting_pairs, 0u);

  const V3 t[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const V3 coplanar_overlap[3] = {{0.2, 0.2, 0}, {2, 0.2, 0}, {0.2, 2, 0}};
  const V3 coplanar_apart[3] = {{0.6, 0.6, 0}, {2, 0.6, 0}, {0.6, 2, 0}};
  const V3 piercing[3] = {{0.2, 0.2, -1}, {0.3, 0.2, 1}, {5, 5, 1}};
  const V3 above[3] = {{0.2, 0.2, 0.1}, {0.3, 0.2, 1}, {5, 5, 1}};
  EXPECT_TRUE(triangles_intersect(t, coplanar_overlap));
  EXPECT_FALSE(triangles_intersect(t, coplanar_apart));
  EXPECT_TRUE(triangles_intersect(t, piercing));
  EXPECT_FALSE(triangles_intersect(t, above));
}

TEST(BuiltinModels, KnotCountsAndTopology) {
  const RawMesh& m = knot().mesh;
  EXPECT_EQ(m.face_count(), 185856u);  // the paper's knot
  EXPECT_EQ(m.vertex_count(), 1452u * 64u);
  expect_valid_solid("knot", m, 1, 0.2, knot().build_s);  // measured 0.59: the tube's inner side
}

// Down to the fewest rings allowed (16; at 10 the chords cut the knot's corners enough to
// intersect).
TEST(BuiltinModels, SmallKnotsAreStillValid) {
  for (int along : {16, 17, 24, 96})
    for (int around : {3, 12}) {
      const RawMesh m = silclip::make_torus_knot(along, around);
      EXPECT_EQ(m.face_count(), 2u * along * around);
      EXPECT_EQ(closed_manifold_problem(m), "") << along << " x " << around;
      EXPECT_EQ(genus(m), 1);
      EXPECT_GT(figures(m).volume, 0);
      EXPECT_EQ(self_intersections(m).intersecting_pairs, 0u) << along << " x " << around;
    }
}

// The tube is embedded when its radius is below the knot's thickness: the smaller of its least
// radius of curvature and half its least doubly-critical self-distance. Both are measured on the
// mesh itself: ring i's centre is the mean of its vertices; the curvature radius at a centre is the
// radius of the circle through it and its two neighbours; and since the chord of an arc of length
// s < pi R_c (curvature at most 1/R_c) is never perpendicular to both ends' tangents, every
// doubly-critical pair is at least pi R_c apart along the knot — so the least distance between
// centres that far apart bounds the doubly-critical distance from below.
TEST(BuiltinModels, KnotTubeIsThinnerThanTheKnot) {
  const RawMesh& m = knot().mesh;
  const int along = 1452, around = 64;
  std::vector<V3> centre(along);
  for (int i = 0; i < along; ++i) {
    V3 c{0, 0, 0};
    for (int j = 0; j < around; ++j) c = c + position(m, static_cast<std::uint32_t>(i * around + j));
    centre[i] = (1.0 / around) * c;
  }
  // Round tube of one radius, each ring perpendicular to the centre line.
  const double tube = norm(position(m, 0) - centre[0]);
  double worst_radius = 0, worst_tilt = 0, step = 0, max_step = 0;
  for (int i = 0; i < along; ++i) {
    const V3 tangent = centre[(i + 1) % along] - centre[(i + along - 1) % along];
    for (int j = 0; j < around; ++j) {
      const V3 d = position(m, static_cast<std::uint32_t>(i * around + j)) - centre[i];
      worst_radius = std::max(worst_radius, std::fabs(norm(d) - tube));
      worst_tilt = std::max(worst_tilt, std::fabs(dot(d, tangent)) / (norm(d) * norm(tangent)));
      // Frame twist: vertex j of ring i+1 should follow vertex j of ring i closely, the seam too.
      const double s = norm(position(m, static_cast<std::uint32_t>(((i + 1) % along) * around + j)) -
                            position(m, static_cast<std::uint32_t>(i * around + j)));
      max_step = std::max(max_step, s);
    }
    step += norm(centre[(i + 1) % along] - centre[i]);
  }
  const double length = step, spacing = length / along;
  EXPECT_LT(worst_radius, 1e-12);
  EXPECT_LT(worst_tilt, 2e-3);  // the discrete central-difference tangent is off by O(spacing^2)
  // Arc-length rings: the outer side of the tube stretches by 1 + tube/R_c <= 1.5.
  EXPECT_LT(max_step, 1.6 * spacing) << "rings twist against each other";

  double min_curvature_radius = 1e300;
  for (int i = 0; i < along; ++i) {
    const V3 a = centre[(i + along - 1) % along], b = centre[i], c = centre[(i + 1) % along];
    const double circumradius = norm(b - a) * norm(c - b) * norm(a - c) / (2 * norm(cross(b - a, c - a)));
    min_curvature_radius = std::min(min_curvature_radius, circumradius);
  }
  const double window = 3.14159265358979 * min_curvature_radius;
  double min_distance = 1e300;
  for (int i = 0; i < along; ++i)
    for (int k = i + 1; k < along; ++k) {
      const double apart = std::min(k - i, along - (k - i)) * spacing;
      if (apart >= window) min_distance = std::min(min_distance, norm(centre[k] - centre[i]));
    }
  const double thickness = std::min(min_curvature_radius, 0.5 * min_distance);
  std::printf("[ figures  ] knot: tube radius %.5f, least curvature radius %.5f (ratio %.3f), half least "
              "distance %.5f (ratio %.3f), length %.4f, ring spacing %.5f, ring-to-ring step %.3f x spacing\n",
              tube, min_curvature_radius, tube / min_curvature_radius, 0.5 * min_distance,
              tube / (0.5 * min_distance), length, spacing, max_step / spacing);
  EXPECT_LT(tube, 0.75 * thickness);
  // The mesh is inscribed in the tube, so it clears itself by nearly 2 (thickness - tube).
  EXPECT_GT(0.5 * min_distance - tube, 10 * spacing);
}

TEST(BuiltinModels, KnotHasNoSelfIntersections) { expect_no_self_intersections("knot", knot().mesh); }

TEST(BuiltinModels, Holes3CountsAndTopology) {
  const RawMesh& m = holes3().mesh;
  EXPECT_EQ(m.face_count(), 188416u);  // the paper's Holes3
  EXPECT_EQ(m.vertex_count(), 94204u);  // V = E - F + 2 - 2g = 94,208 quads' worth, less 4
  expect_valid_solid("holes3", m, 3, 0.02, holes3().build_s);  // measured 0.059: narrow columns
}

TEST(BuiltinModels, Holes3EveryLevelIsValid) {
  for (int level = 0; level <= 3; ++level) {
    const RawMesh m = silclip::make_holes3(level);
    const std::size_t quads = 92u << (2 * level);
    EXPECT_EQ(m.face_count(), 2 * quads) << level;
    EXPECT_EQ(m.vertex_count(), quads - 4) << level;
    EXPECT_EQ(closed_manifold_problem(m), "") << level;
    EXPECT_EQ(genus(m), 3) << level;
    EXPECT_GT(figures(m).volume, 0) << level;
    EXPECT_EQ(self_intersections(m).intersecting_pairs, 0u) << level;  // level 0: coplanar faces
  }
}

TEST(BuiltinModels, Holes3HasNoSelfIntersections) { expect_no_self_intersections("holes3", holes3().mesh); }

// The plate's layout cannot be mirror-symmetric (10 columns, 3 holes); its widths are fitted so the
// surface nearly is, about x = 0, the middle hole's centre. Measured as the distance of each
// mirrored vertex from the tangent plane of its nearest vertex (the sampling gap along the surface
// does not count).
TEST(BuiltinModels, Holes3LooksSymmetric) {
  const RawMesh& m = holes3().mesh;
  const std::size_t nv = m.vertex_count();
  std::vector<V3> normal(nv, V3{0, 0, 0});
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const V3 n = cross(corner(m, f, 1) - corner(m, f, 0), corner(m, f, 2) - corner(m, f, 0));
    for (int k = 0; k < 3; ++k) normal[m.triangles[3 * f + k]] = normal[m.triangles[3 * f + k]] + n;
  }
  std::vector<std::uint32_t> by_x(nv);
  std::iota(by_x.begin(), by_x.end(), 0u);
  std::sort(by_x.begin(), by_x.end(), [&](std::uint32_t a, std::uint32_t b) { return m.positions[3 * a] < m.positions[3 * b]; });
  std::vector<double> xs(nv);
  for (std::size_t i = 0; i < nv; ++i) xs[i] = m.positions[3 * by_x[i]];
  double sum_sq = 0, worst = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    const V3 p = position(m, v), q{-p.x, p.y, p.z};
    const std::size_t at = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), q.x) - xs.begin());
    double best = 1e300;
    std::uint32_t nearest = 0;
    for (std::size_t i = at; i < nv && xs[i] - q.x < best; ++i)
      if (norm(position(m, by_x[i]) - q) < best) best = norm(position(m, by_x[i]) - q), nearest = by_x[i];
    for (std::size_t i = at; i-- > 0 && q.x - xs[i] < best;)
      if (norm(position(m, by_x[i]) - q) < best) best = norm(position(m, by_x[i]) - q), nearest = by_x[i];
    const double off = std::fabs(dot(q - position(m, nearest), normal[nearest])) / norm(normal[nearest]);
    sum_sq += off * off;
    worst = std::max(worst, off);
  }
  const Figures g = figures(m);
  const double length = g.hi.x - g.lo.x, rms = std::sqrt(sum_sq / static_cast<double>(nv));
  std::printf("[ figures  ] holes3: mirror asymmetry RMS %.5f (%.3f%% of length), worst %.5f (%.3f%%)\n", rms,
              100 * rms / length, worst, 100 * worst / length);
  EXPECT_LT(rms, 0.002 * length);
  EXPECT_LT(worst, 0.01 * length);
}

TEST(BuiltinModels, SphereCountsAndTopology) {
  const RawMesh& m = sphere().mesh;
  EXPECT_EQ(m.face_count(), 5120u);
  EXPECT_EQ(m.vertex_count(), 2562u);
  expect_valid_solid("sphere", m, 0, 0.5, sphere().build_s);  // measured 0.93
  EXPECT_EQ(self_intersections(m).intersecting_pairs, 0u);
}

TEST(BuiltinModels, SphereEveryLevel) {
  for (int level = 0; level <= 7; ++level) {
    const RawMesh m = silclip::make_icosphere(level);
    const std::size_t faces = 20u << (2 * level);
    EXPECT_EQ(m.face_count(), faces) << level;
    EXPECT_EQ(m.vertex_count(), faces / 2 + 2) << level;
    double worst = 0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      worst = std::max(worst, std::fabs(norm(position(m, static_cast<std::uint32_t>(v))) - 1));
    EXPECT_LT(worst, 1e-14) << level;
    if (level <= 5) {
      EXPECT_EQ(closed_manifold_problem(m), "") << level;
      EXPECT_EQ(genus(m), 0) << level;
      EXPECT_GT(figures(m).volume, 0) << level;
    }
  }
}

TEST(BuiltinModels, NamesSelectModels) {
  EXPECT_TRUE(silclip::is_builtin_model("builtin:knot"));
  EXPECT_TRUE(silclip::is_builtin_model("builtin:cube"));  // asks for a built-in, an unknown one
  EXPECT_FALSE(silclip::is_builtin_model("knot.obj"));
  EXPECT_FALSE(silclip::is_builtin_model("Builtin:knot"));
  EXPECT_FALSE(silclip::is_builtin_model("builtin"));
  EXPECT_FALSE(silclip::is_builtin_model(""));

  EXPECT_EQ(silclip::make_builtin_model("builtin:sphere").face_count(), 5120u);
  EXPECT_EQ(silclip::make_builtin_model("builtin:sphere?level=0").face_count(), 20u);
  EXPECT_EQ(silclip::make_builtin_model("builtin:sphere?level=7").face_count(), 327680u);
  EXPECT_EQ(silclip::make_builtin_model("builtin:knot").triangles, knot().mesh.triangles);
  EXPECT_EQ(silclip::make_builtin_model("builtin:holes3").positions, holes3().mesh.positions);
}

TEST(BuiltinModels, SizesAreParameters) {
  EXPECT_EQ(silclip::make_builtin_model("builtin:holes3?level=2").face_count(), 2u * 92 * 16);
  EXPECT_EQ(silclip::make_builtin_model("builtin:holes3?level=5").positions, holes3().mesh.positions);
  const silclip::RawMesh k = silclip::make_builtin_model("builtin:knot?along=40&around=8");
  EXPECT_EQ(k.face_count(), 2u * 40 * 8);
  EXPECT_EQ(k.triangles, silclip::make_torus_knot(40, 8).triangles);
  // Any order; a parameter left out keeps its default.
  EXPECT_EQ(silclip::make_builtin_model("builtin:knot?around=8&along=40").positions, k.positions);
  EXPECT_EQ(silclip::make_builtin_model("builtin:knot?around=3").face_count(), 2u * 1452 * 3);
  EXPECT_EQ(silclip::make_builtin_model("builtin:sphere?level=8").face_count(), 1310720u);
  EXPECT_EQ(closed_manifold_problem(silclip::make_builtin_model("builtin:knot?along=16&around=3")), "");
  // Each size in range, the product not: refused before anything is allocated.
  try {
    silclip::make_builtin_model("builtin:knot?along=16384&around=1024");
    ADD_FAILURE() << "no error for 33,554,432 faces";
  } catch (const silclip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("33554432 faces"), std::string::npos) << e.what();
  }
}

TEST(BuiltinModels, BadNamesThrowOneLineListingValidNames) {
  for (const char* name : {"builtin:cube", "builtin:", "builtin:Knot", "builtin:knot?level=2", "builtin:sphere?",
                           "builtin:sphere?level=", "builtin:sphere?level=9", "builtin:sphere?level=-1",
                           "builtin:sphere?level=1x", "builtin:sphere?level=04", "builtin:sphere?lvl=3",
                           "builtin:sphere\n?level=3", "knot", "builtin:holes3?level=7", "builtin:holes3?level=2&level=2",
                           "builtin:knot?along=15", "builtin:knot?around=2", "builtin:knot?along=40&",
                           "builtin:knot?along=40&&around=8", "builtin:knot?along=40&around=8&along=41",
                           "builtin:knot?level=2", "builtin:knot?along=99999999999", "builtin:holes3?level=+2"}) {
    try {
      silclip::make_builtin_model(name);
      ADD_FAILURE() << "no error for '" << name << "'";
    } catch (const silclip::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("builtin:knot"), std::string::npos) << what;
      EXPECT_NE(what.find("builtin:sphere"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST(BuiltinModels, BadParametersThrow) {
  EXPECT_THROW(silclip::make_icosphere(-1), silclip::InputError);
  EXPECT_THROW(silclip::make_icosphere(9), silclip::InputError);
  EXPECT_THROW(silclip::make_holes3(-1), silclip::InputError);
  EXPECT_THROW(silclip::make_holes3(7), silclip::InputError);
  EXPECT_THROW(silclip::make_torus_knot(15, 64), silclip::InputError);
  EXPECT_THROW(silclip::make_torus_knot(1452, 2), silclip::InputError);
}

}  // namespace
