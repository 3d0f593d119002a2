#include "hull/deviation_bound.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

#include "geom/parallel_for.h"
#include "geom/point_triangle.h"

namespace silclip {

namespace {

constexpr std::size_t kFirstBudget = 64;     // cells per face in the first round
constexpr std::size_t kBudgetGrowth = 8;     // each later round: this many times the last
constexpr std::size_t kCellsPerFace = 1024;   // the whole call: at most this many cells per face
constexpr std::size_t kMinTotalCells = 65536;
constexpr double kFloorRelative = 1e-6;      // of the diagonal of `from`'s box
constexpr double kMarginUlps = 64;

// One evaluated point: where it is on the face (barycentrics u, v), its coordinates, its
// distance to `to`, the nearest point of `to` and its face.
struct Sample {
  double u = 0, v = 0;
  double p[3] = {0, 0, 0};
  double d = 0;
  double n[3] = {0, 0, 0};
  std::uint32_t face = std::numeric_limits<std::uint32_t>::max();
};

struct Cell {
  std::uint32_t corner[3];  // indices into the face's samples
  double bound = 0;
  std::uint32_t order = 0;  // creation order: breaks ties, so the heap's pops are reproducible
};

struct CellLess {
  bool operator()(const Cell& a, const Cell& b) const {
    if (a.bound != b.bound) return a.bound < b.bound;
    return a.order > b.order;
  }
};

double distance3(const double* a, const double* b) {
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return std::sqrt(x * x + y * y + z * z);
}

struct FaceResult {
  double upper = 0, lower = 0;
  std::size_t cells = 0;
  bool exhausted = false;  // the budget ran out with cells above the threshold
};

class FaceRefiner {
 public:
  FaceRefiner(const RawMesh& from, const SurfaceDistance& to, const std::vector<Sample>& vertex_samples,
              double rel_tolerance, double floor)
      : from_(from), to_(to), vertex_samples_(vertex_samples), tolerance_(rel_tolerance), floor_(floor) {}

  FaceResult refine(std::size_t f, double global_lower, std::size_t budget) {
    samples_.clear();
    heap_ = {};
    order_ = 0;
    for (int c = 0; c < 3; ++c) corner_[c] = &from_.positions[3 * std::size_t{from_.triangles[3 * f + c]}];
    static const double kCornerUv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    for (int c = 0; c < 3; ++c) {
      Sample s = vertex_samples_[from_.triangles[3 * f + c]];
      s.u = kCornerUv[c][0];
      s.v = kCornerUv[c][1];
      samples_.push_back(s);
    }
    FaceResult r;
    local_lower_ = std::max({samples_[0].d, samples_[1].d, samples_[2].d});
    push_cell(0, 1, 2, r);
    while (!heap_.empty()) {
      const Cell top = heap_.top();
      const double threshold = std::max(global_lower, local_lower_) * (1 + tolerance_) + floor_;
      if (top.bound <= threshold) break;
      if (r.cells + 2 > budget) {
        r.exhausted = true;
        break;
      }
      heap_.pop();
      const std::uint32_t a = top.corner[0], b = top.corner[1], c = top.corner[2];
      // Longest-edge bisection: a sliver's halves are less thin (a split in 4 would keep its
      // shape), and the angles of the cells stay bounded below.
      const double ab2 = distance3(samples_[a].p, samples_[b].p), bc2 = distance3(samples_[b].p, samples_[c].p),
                   ca2 = distance3(samples_[c].p, samples_[a].p);
      std::uint32_t p = a, q = b, o = c;  // split edge p q, opposite corner o
      if (bc2 > ab2 && bc2 >= ca2) p = b, q = c, o = a;
      else if (ca2 > ab2 && ca2 > bc2) p = c, q = a, o = b;
      const std::uint32_t mid = midpoint(p, q);
      push_cell(p, mid, o, r);
      push_cell(mid, q, o, r);
    }
    r.upper = heap_.empty() ? local_lower_ : heap_.top().bound;
    r.lower = local_lower_;
    return r;
  }

 private:
  std::uint32_t add_sample(double u, double v) {
    Sample s;
    s.u = u;
    s.v = v;
    const double *A = corner_[0], *B = corner_[1], *C = corner_[2];
    for (int k = 0; k < 3; ++k) s.p[k] = A[k] + (u * (B[k] - A[k]) + v * (C[k] - A[k]));
    s.d = to_.distance(s.p, s.n, &s.face);
    local_lower_ = std::max(local_lower_, s.d);
    samples_.push_back(s);
    return static_cast<std::uint32_t>(samples_.size() - 1);
  }

  // Halves of dyadic barycentrics are exact.
  std::uint32_t midpoint(std::uint32_t a, std::uint32_t b) {
    return add_sample(0.5 * (samples_[a].u + samples_[b].u), 0.5 * (samples_[a].v + samples_[b].v));
  }

  void push_cell(std::uint32_t a, std::uint32_t b, std::uint32_t c, FaceResult& r) {
    // The centroid: thirds are not dyadic, but the centre is only a point of the cell whose
    // distance is evaluated; the corners (exact) are what the bounds range over.
    const Sample& sa = samples_[a];
    const Sample& sb = samples_[b];
    const Sample& sc = samples_[c];
    const std::uint32_t centre = add_sample((sa.u + sb.u + sc.u) / 3, (sa.v + sb.v + sc.v) / 3);
    const Sample* corners[3] = {&samples_[a], &samples_[b], &samples_[c]};
    const Sample& m = samples_[centre];
    // Lipschitz: d(c) + the largest corner distance to c.
    double radius = 0;
    for (const Sample* s : corners) radius = std::max(radius, distance3(s->p, m.p));
    double bound = m.d + radius;
    // Convex: for each nearest face t found (of the centre and the corners), the largest
    // corner distance to t.
    const Sample* sites[4] = {&m, corners[0], corners[1], corners[2]};
    std::uint32_t tried[4];
    int n_tried = 0;
    for (const Sample* q : sites) {
      const std::uint32_t t = q->face;
      if (t >= target_.face_count() || std::find(tried, tried + n_tried, t) != tried + n_tried) continue;
      tried[n_tried++] = t;
      double worst2 = 0;
      for (const Sample* s : corners) worst2 = std::max(worst2, distance2_to_face(t, s->p));
      bound = std::min(bound, std::sqrt(worst2));
    }
    // Convex, piecewise: where the nearest faces differ, the cell cut into the parts nearer to
    // each sample's nearest point than to the others', each part against that sample's face.
    if (n_tried > 1) bound = std::min(bound, partition_bound(sites, corners, m.p));
    // Two nearest faces that share an edge: the cell cut by the plane that bisects their
    // dihedral angle (the reflection across it swaps the two faces' half-planes, so each side
    // is where its face's half-plane is the nearer), each side against its face.
    if (n_tried == 2) bound = std::min(bound, hinge_bound(tried[0], tried[1], corners, m.p));
    ++r.cells;
    heap_.push(Cell{{a, b, c}, bound, order_++});
  }

  double distance2_to_face(std::uint32_t t, const double p[3]) const {
    const double* T[3];
    for (int j = 0; j < 3; ++j) T[j] = &target_.positions[3 * std::size_t{target_.triangles[3 * std::size_t{t} + std::size_t(j)]}];
    return point_triangle_distance2(T[0], T[1], T[2], p);
  }

  // The regions {x in the cell : |x − n_j| ≤ |x − n_k| for every k} (n the sites' nearest
  // points) are convex polygons that cover the cell, whatever the sites; over region j,
  // d ≤ dist(·, face of site j), convex, so its maximum is at the region's vertices. Computed
  // relative to `origin` (a point of the cell) so it keeps its precision far from the origin.
  double partition_bound(const Sample* const sites[4], const Sample* const corners[3], const double origin[3]) const {
    double site[4][3], norm2[4];
    for (int j = 0; j < 4; ++j) {
      if (sites[j]->face >= target_.face_count()) return std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) site[j][k] = sites[j]->n[k] - origin[k];
      norm2[j] = site[j][0] * site[j][0] + site[j][1] * site[j][1] + site[j][2] * site[j][2];
    }
    double worst2 = 0;
    for (int j = 0; j < 4; ++j) {
      double poly[8][3];
      int count = 3;
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) poly[c][k] = corners[c]->p[k] - origin[k];
      for (int o = 0; o < 4 && count > 0; ++o) {
        if (o == j) continue;
        // Keep s(y) = 2 y·(n_o − n_j) − (|n_o|² − |n_j|²) ≤ 0: nearer to n_j than to n_o.
        const double w[3] = {2 * (site[o][0] - site[j][0]), 2 * (site[o][1] - site[j][1]), 2 * (site[o][2] - site[j][2])};
        const double rhs = norm2[o] - norm2[j];
        if (w[0] == 0 && w[1] == 0 && w[2] == 0) continue;  // the same point: no cut
        double side[8];
        for (int i = 0; i < count; ++i) side[i] = w[0] * poly[i][0] + w[1] * poly[i][1] + w[2] * poly[i][2] - rhs;
        count = clip(poly, count, side);
      }
      for (int i = 0; i < count; ++i) {
        const double q[3] = {poly[i][0] + origin[0], poly[i][1] + origin[1], poly[i][2] + origin[2]};
        worst2 = std::max(worst2, distance2_to_face(sites[j]->face, q));
      }
    }
    return std::sqrt(worst2);
  }

  // Keeps the part of polygon `poly` (count vertices) where value ≤ 0, value given per vertex
  // and linear along the edges (Sutherland–Hodgman, one plane); returns the new count.
  static int clip(double poly[8][3], int count, const double value[8]) {
    double next[8][3];
    int kept = 0;
    for (int i = 0; i < count; ++i) {
      const int i1 = (i + 1) % count;
      if (value[i] <= 0) std::copy(poly[i], poly[i] + 3, next[kept++]);
      if ((value[i] < 0 && value[i1] > 0) || (value[i] > 0 && value[i1] < 0)) {
        const double t = value[i] / (value[i] - value[i1]);
        for (int k = 0; k < 3; ++k) next[kept][k] = poly[i][k] + t * (poly[i1][k] - poly[i][k]);
        ++kept;
      }
    }
    for (int i = 0; i < kept; ++i) std::copy(next[i], next[i] + 3, poly[i]);
    return kept;
  }

  double hinge_bound(std::uint32_t f, std::uint32_t g, const Sample* const corners[3], const double origin[3]) const {
    const std::uint32_t* F = &target_.triangles[3 * std::size_t{f}];
    const std::uint32_t* G = &target_.triangles[3 * std::size_t{g}];
    int shared = 0;
    std::uint32_t edge[2] = {0, 0}, apex_f = F[0], apex_g = G[0];
    for (int i = 0; i < 3; ++i) {
      const bool in_g = F[i] == G[0] || F[i] == G[1] || F[i] == G[2];
      if (in_g && shared < 2) edge[shared++] = F[i];
      if (!in_g) apex_f = F[i];
    }
    for (int i = 0; i < 3; ++i)
      if (G[i] != edge[0] && G[i] != edge[1]) apex_g = G[i];
    if (shared != 2) return std::numeric_limits<double>::infinity();
    auto rel = [&](std::uint32_t v, double out[3]) {
      for (int k = 0; k < 3; ++k) out[k] = target_.positions[3 * std::size_t{v} + std::size_t(k)] - origin[k];
    };
    double a[3], b[3], pf[3], pg[3];
    rel(edge[0], a);
    rel(edge[1], b);
    rel(apex_f, pf);
    rel(apex_g, pg);
    const double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    if (!(e2 > 0)) return std::numeric_limits<double>::infinity();
    // u_f, u_g: unit directions into each face, perpendicular to the edge.
    double uf[3], ug[3];
    auto inward = [&](const double* apex, double* u) {
      const double w[3] = {apex[0] - a[0], apex[1] - a[1], apex[2] - a[2]};
      const double t = (w[0] * e[0] + w[1] * e[1] + w[2] * e[2]) / e2;
      for (int k = 0; k < 3; ++k) u[k] = w[k] - t * e[k];
      const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (!(l > 0)) return false;
      for (int k = 0; k < 3; ++k) u[k] /= l;
      return true;
    };
    if (!inward(pf, uf) || !inward(pg, ug)) return std::numeric_limits<double>::infinity();
    const double n[3] = {uf[0] - ug[0], uf[1] - ug[1], uf[2] - ug[2]};
    double poly[8][3], value[8];
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) poly[c][k] = corners[c]->p[k] - origin[k];
      value[c] = n[0] * (poly[c][0] - a[0]) + n[1] * (poly[c][1] - a[1]) + n[2] * (poly[c][2] - a[2]);
    }
    double worst2 = 0;
    for (int side = 0; side < 2; ++side) {
      // Face f's side: n·(y − a) ≥ 0; face g's: ≤ 0 — the same values, negated.
      double part[8][3], v[8];
      for (int c = 0; c < 3; ++c) {
        std::copy(poly[c], poly[c] + 3, part[c]);
        v[c] = side == 0 ? -value[c] : value[c];
      }
      const int count = clip(part, 3, v);
      for (int i = 0; i < count; ++i) {
        const double q[3] = {part[i][0] + origin[0], part[i][1] + origin[1], part[i][2] + origin[2]};
        worst2 = std::max(worst2, distance2_to_face(side == 0 ? f : g, q));
      }
    }
    return std::sqrt(worst2);
  }

  const RawMesh& from_;
  const SurfaceDistance& to_;
  const RawMesh& target_ = to_.mesh();
  const std::vector<Sample>& vertex_samples_;
  const double tolerance_, floor_;
  const double* corner_[3] = {nullptr, nullptr, nullptr};
  std::vector<Sample> samples_;
  std::priority_queue<Cell, std::vector<Cell>, CellLess> heap_;
  std::uint32_t order_ = 0;
  double local_lower_ = 0;
};

}  // namespace

DeviationBound deviation_bound(const RawMesh& from, const SurfaceDistance& to, double rel_tolerance,
                               unsigned threads, const CancelFlag* cancel) {
  DeviationBound out;
  const std::size_t nf = from.face_count(), nv = from.vertex_count();
  if (nf == 0) return out;
  const double tolerance = rel_tolerance > 0 && std::isfinite(rel_tolerance) ? rel_tolerance : 0.0;
  double lo[3], hi[3], max_abs = 0;
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = from.positions[std::size_t(k)];
  for (std::size_t i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = from.positions[3 * i + std::size_t(k)];
      lo[k] = std::min(lo[k], x);
      hi[k] = std::max(hi[k], x);
      max_abs = std::max(max_abs, std::fabs(x));
    }
  const double diagonal = distance3(lo, hi);
  const double floor = kFloorRelative * diagonal;

  // Every vertex once: its distance and nearest point, shared by the faces around it.
  std::vector<Sample> vertex_samples(nv);
  parallel_for(nv, chunked_options(threads, cancel, 1024), [&](std::size_t i) {
    Sample& s = vertex_samples[i];
    std::copy(&from.positions[3 * i], &from.positions[3 * i] + 3, s.p);
    s.d = to.distance(s.p, s.n, &s.face);
  });
  double lower = 0;
  for (const Sample& s : vertex_samples) lower = std::max(lower, s.d);
  if (!std::isfinite(lower)) {
    out.upper = out.lower = std::numeric_limits<double>::infinity();
    return out;
  }
  // The centroids raise the lower bound before any face is refined.
  std::vector<double> centroid_d(nf);
  parallel_for(nf, chunked_options(threads, cancel, 1024), [&](std::size_t f) {
    double c[3] = {0, 0, 0};
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[k] += from.positions[3 * std::size_t{from.triangles[3 * f + std::size_t(j)]} + std::size_t(k)];
    for (double& x : c) x /= 3;
    centroid_d[f] = to.distance(c);
  });
  for (double d : centroid_d) lower = std::max(lower, d);

  std::vector<FaceResult> results(nf);
  ParallelOptions po;
  po.threads = threads;
  po.chunk = 16;
  po.min_per_worker = 16;
  po.cancel = cancel;
  std::vector<FaceRefiner> refiners;
  const unsigned workers = parallel_workers(nf, po);
  for (unsigned w = 0; w < workers; ++w) refiners.emplace_back(from, to, vertex_samples, tolerance, floor);

  // Round 1: every face; later rounds: the faces that used their budget up, worst first, with
  // a larger budget, while the whole call's cells allow.
  std::vector<std::uint32_t> todo(nf);
  std::iota(todo.begin(), todo.end(), 0u);
  const std::size_t total_budget = std::max(kMinTotalCells, kCellsPerFace * nf);
  std::size_t spent = 0, budget = kFirstBudget;
  while (!todo.empty()) {
    const double round_lower = lower;
    parallel_for_workers(todo.size(), po, [&](std::size_t i, unsigned w) {
      results[todo[i]] = refiners[w].refine(todo[i], round_lower, budget);
    });
    for (std::uint32_t f : todo) {
      spent += results[f].cells;
      out.cells += results[f].cells;
      lower = std::max(lower, results[f].lower);
    }
    std::vector<std::uint32_t> again;
    for (std::uint32_t f : todo)
      if (results[f].exhausted) again.push_back(f);
    std::sort(again.begin(), again.end(), [&](std::uint32_t a, std::uint32_t b) {
      return results[a].upper != results[b].upper ? results[a].upper > results[b].upper : a < b;
    });
    budget *= kBudgetGrowth;
    std::size_t fit = 0;
    while (fit < again.size() && spent + (fit + 1) * budget <= total_budget) ++fit;
    again.resize(fit);
    todo.swap(again);
  }

  double upper = lower;
  for (const FaceResult& r : results) upper = std::max(upper, r.upper);
  out.lower = lower;
  out.upper = upper + kMarginUlps * std::numeric_limits<double>::epsilon() * (max_abs + diagonal + upper);
  return out;
}

}  // namespace silclip
