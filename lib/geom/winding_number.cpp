// silclip — generalised winding numbers (see winding_number.h).
#include "geom/winding_number.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "geom/face_bvh.h"
#include "geom/parallel_for.h"

namespace silclip {

namespace {

constexpr double kFourPi = 4.0 * M_PI;
// Rounding bounds of det and of the denominator, relative to |a||b||c| (winding_number.h):
// about 42 u and 24 u by the usual forward analysis of a 3x3 determinant and of four products
// of norms, doubled; and the ill-conditioned zone near an edge or corner of the face.
constexpr double kDetRounding = 1e-14;
constexpr double kCornerZone = 1e-11;

inline double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline const double* vertex(const double* positions, std::uint32_t v) {
  return positions + 3 * static_cast<std::size_t>(v);
}

inline double face_solid_angle(const double* positions, const std::uint32_t* t, const double q[3],
                               bool& near) {
  return solid_angle(vertex(positions, t[0]), vertex(positions, t[1]), vertex(positions, t[2]), q,
                     &near);
}

// ---- hierarchy (Jacobson et al. 2013, §3.2) -------------------------------------------------

constexpr std::uint32_t kLeafFaces = 8;

using DirectedEdge = std::pair<std::uint32_t, std::uint32_t>;

// The boundary of a chain of directed edges: (i, j) and (j, i) cancel, what is left is kept
// with its multiplicity, in a deterministic order (by the sorted vertex pair).
void cancel_edges(std::vector<DirectedEdge>& edges) {
  struct Keyed {
    std::uint32_t lo, hi;
    int sign;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(edges.size());
  for (const auto& [i, j] : edges) {
    if (i == j) continue;
    keyed.push_back(i < j ? Keyed{i, j, +1} : Keyed{j, i, -1});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& x, const Keyed& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  edges.clear();
  for (std::size_t k = 0; k < keyed.size();) {
    std::size_t m = k;
    int sum = 0;
    while (m < keyed.size() && keyed[m].lo == keyed[k].lo && keyed[m].hi == keyed[k].hi)
      sum += keyed[m++].sign;
    for (; sum > 0; --sum) edges.emplace_back(keyed[k].lo, keyed[k].hi);
    for (; sum < 0; ++sum) edges.emplace_back(keyed[k].hi, keyed[k].lo);
    k = m;
  }
}

// The face hierarchy (geom/face_bvh.h) with each inner node's cap as side data: the fan of
// triangles (apex, i, j) over the node's boundary edges (i, j), apex the first boundary edge's
// first vertex; kept where it has fewer triangles than the node has faces.
class Hierarchy {
 public:
  Hierarchy(const double* positions, const std::uint32_t* triangles, std::size_t face_count,
            unsigned threads, const CancelFlag* cancel)
      : positions_(positions), triangles_(triangles) {
    FaceBvhOptions options;
    options.leaf_size = kLeafFaces;
    options.threads = threads;
    options.cancel = cancel;
    tree_.build(positions, triangles, face_count, options);
    caps_.resize(tree_.node_count());
    std::vector<DirectedEdge> boundary;
    if (!tree_.empty()) make_caps(0, boundary);
  }

  double evaluate(const double q[3], bool& near) const {
    double sum = 0;
    tree_.traverse(
        [&](std::uint32_t i) {
          const FaceBvh::Node& n = tree_.node(i);
          const Cap& cap = caps_[i];
          if (n.leaf() || cap.count == 0 || !outside(n, q)) return true;
          bool cap_near = false;
          double s = 0;
          for (std::uint32_t k = cap.first; k < cap.first + cap.count; ++k)
            s += face_solid_angle(positions_, cap_triangles_.data() + 3 * std::size_t{k}, q, cap_near);
          if (cap_near) return true;  // a cap triangle near q: open the node instead
          sum += s;
          return false;
        },
        [&](std::uint32_t i) {
          const FaceBvh::Node& n = tree_.node(i);
          for (std::uint32_t s = n.first; s < n.first + n.count; ++s)
            sum += face_solid_angle(positions_, triangles_ + 3 * std::size_t{tree_.face_at(s)}, q, near);
        });
    return sum;
  }

 private:
  struct Cap {
    std::uint32_t first = 0, count = 0;  // cap_triangles_[first, first + count); 0: none
  };

  static bool outside(const FaceBvh::Node& n, const double q[3]) {
    const double *lo = n.lo(), *hi = n.hi();
    return q[0] < lo[0] || q[0] > hi[0] || q[1] < lo[1] || q[1] > hi[1] || q[2] < lo[2] || q[2] > hi[2];
  }

  // The boundary edges of node i's faces into `boundary`; the caps of i's subtree.
  void make_caps(std::uint32_t i, std::vector<DirectedEdge>& boundary) {
    const FaceBvh::Node& n = tree_.node(i);
    boundary.clear();
    if (n.leaf()) {
      for (std::uint32_t s = n.first; s < n.first + n.count; ++s) {
        const std::uint32_t* t = triangles_ + 3 * std::size_t{tree_.face_at(s)};
        for (int c = 0; c < 3; ++c) boundary.emplace_back(t[c], t[(c + 1) % 3]);
      }
      cancel_edges(boundary);
      return;
    }
    std::vector<DirectedEdge> right_boundary;
    make_caps(i + 1, boundary);
    make_caps(n.first, right_boundary);
    boundary.insert(boundary.end(), right_boundary.begin(), right_boundary.end());
    cancel_edges(boundary);
    std::size_t cap_size = 0;
    const std::uint32_t apex = boundary.empty() ? 0 : boundary.front().first;
    for (const auto& [a, b] : boundary) cap_size += (a != apex && b != apex);
    const std::uint32_t faces = subtree_faces(i);
    if (cap_size < faces) {
      caps_[i].first = static_cast<std::uint32_t>(cap_triangles_.size() / 3);
      caps_[i].count = static_cast<std::uint32_t>(cap_size);
      for (const auto& [a, b] : boundary)
        if (a != apex && b != apex) cap_triangles_.insert(cap_triangles_.end(), {apex, a, b});
    }
  }

  // Faces under node i: its leaves' slots are contiguous, from its first leaf to its last.
  std::uint32_t subtree_faces(std::uint32_t i) const {
    std::uint32_t first = i, last = i;
    while (!tree_.node(first).leaf()) first = first + 1;
    while (!tree_.node(last).leaf()) last = tree_.node(last).first;
    return tree_.node(last).first + tree_.node(last).count - tree_.node(first).first;
  }

  const double* positions_;
  const std::uint32_t* triangles_;
  FaceBvh tree_;
  std::vector<Cap> caps_;                     // per node
  std::vector<std::uint32_t> cap_triangles_;  // 3 vertex indices per cap triangle
};

}  // namespace

double solid_angle(const double A[3], const double B[3], const double C[3], const double q[3],
                   bool* near_surface) {
  const double a[3] = {A[0] - q[0], A[1] - q[1], A[2] - q[2]};
  const double b[3] = {B[0] - q[0], B[1] - q[1], B[2] - q[2]};
  const double c[3] = {C[0] - q[0], C[1] - q[1], C[2] - q[2]};
  const double la = std::sqrt(dot3(a, a)), lb = std::sqrt(dot3(b, b)), lc = std::sqrt(dot3(c, c));
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
                     a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double den = la * lb * lc + dot3(a, b) * lc + dot3(b, c) * la + dot3(c, a) * lb;
  const double scale = la * lb * lc;
  if (near_surface) {
    const double adet = std::fabs(det);
    if ((adet <= kDetRounding * scale && den <= 0) ||
        (adet <= kCornerZone * scale && std::fabs(den) <= kCornerZone * scale))
      *near_surface = true;
  }
  if (det == 0) return 0;  // q in the face's plane: the principal value
  return 2 * std::atan2(det, den);
}

double winding_number(const double* positions, const std::uint32_t* triangles,
                      std::size_t face_count, const double q[3], bool* near_surface) {
  bool near = false;
  double sum = 0;
  for (std::size_t f = 0; f < face_count; ++f)
    sum += face_solid_angle(positions, triangles + 3 * f, q, near);
  if (near_surface && near) *near_surface = true;
  return sum / kFourPi;
}

void winding_numbers(const double* positions, const std::uint32_t* triangles,
                     std::size_t face_count, const double* queries, std::size_t query_count,
                     double* winding, std::uint8_t* near_surface,
                     const WindingNumberOptions& options) {
  if (query_count == 0) return;
  ParallelOptions parallel;
  parallel.threads = options.threads;
  parallel.chunk = 256;
  parallel.min_per_worker = 1;  // with chunks of 256: never more than one worker per 256 queries
  parallel.cancel = options.cancel;
  std::optional<Hierarchy> tree;  // none: brute force
  if (options.hierarchical && face_count > kLeafFaces)
    tree.emplace(positions, triangles, face_count, options.threads, options.cancel);

  parallel_for(query_count, parallel, [&](std::size_t i) {
    bool near = false;
    const double* q = queries + 3 * i;
    winding[i] = tree ? tree->evaluate(q, near) / kFourPi
                      : winding_number(positions, triangles, face_count, q, &near);
    if (near_surface) near_surface[i] = near ? 1 : 0;
  });
}

}  // namespace silclip
