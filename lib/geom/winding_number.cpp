// silclip — generalised winding numbers (see winding_number.h).
#include "geom/winding_number.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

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

// Depth-first order: an inner node's first child follows it, `right` is its second child.
struct Node {
  double lo[3], hi[3];  // closed box of the node's corners (exact: min and max of coordinates)
  std::uint32_t first = 0, count = 0;  // faces order[first, first + count)
  std::uint32_t right = 0;             // 0 for a leaf
  std::uint32_t cap_first = 0, cap_count = 0;
  bool use_cap = false;  // the cap has fewer triangles than the node has faces
};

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

class Hierarchy {
 public:
  Hierarchy(const double* positions, const std::uint32_t* triangles, std::size_t face_count)
      : positions_(positions), triangles_(triangles), order_(face_count) {
    for (std::size_t f = 0; f < face_count; ++f) order_[f] = static_cast<std::uint32_t>(f);
    centroids_.resize(3 * face_count);
    for (std::size_t f = 0; f < face_count; ++f)
      for (int k = 0; k < 3; ++k) {
        double s = 0;
        for (int c = 0; c < 3; ++c) s += vertex(positions, triangles[3 * f + c])[k];
        centroids_[3 * f + k] = s / 3;
      }
    nodes_.reserve(2 * (face_count / kLeafFaces + 1));
    std::vector<DirectedEdge> boundary;
    if (face_count > 0) build(0, static_cast<std::uint32_t>(face_count), boundary);
    centroids_.clear();
    centroids_.shrink_to_fit();
  }

  double evaluate(const double q[3], bool& near) const {
    if (nodes_.empty()) return 0;
    double sum = 0;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (n.right == 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
          sum += face_solid_angle(positions_, triangles_ + 3 * static_cast<std::size_t>(order_[k]),
                                  q, near);
        continue;
      }
      if (n.use_cap && outside(n, q)) {
        bool cap_near = false;
        double s = 0;
        for (std::uint32_t k = n.cap_first; k < n.cap_first + n.cap_count; ++k)
          s += face_solid_angle(positions_, caps_.data() + 3 * static_cast<std::size_t>(k), q,
                                cap_near);
        if (!cap_near) {
          sum += s;
          continue;
        }
      }
      const std::uint32_t self = static_cast<std::uint32_t>(&n - nodes_.data());
      stack[top++] = n.right;
      stack[top++] = self + 1;
    }
    return sum;
  }

 private:
  static bool outside(const Node& n, const double q[3]) {
    return q[0] < n.lo[0] || q[0] > n.hi[0] || q[1] < n.lo[1] || q[1] > n.hi[1] ||
           q[2] < n.lo[2] || q[2] > n.hi[2];
  }

  // Builds the subtree over order_[first, last); `boundary` receives its boundary edges.
  std::uint32_t build(std::uint32_t first, std::uint32_t last,
                      std::vector<DirectedEdge>& boundary) {
    const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    {
      Node& n = nodes_[index];
      n.first = first;
      n.count = last - first;
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = INFINITY;
        n.hi[k] = -INFINITY;
      }
      for (std::uint32_t i = first; i < last; ++i)
        for (int c = 0; c < 3; ++c) {
          const double* p = vertex(positions_, triangles_[3 * static_cast<std::size_t>(order_[i]) + c]);
          for (int k = 0; k < 3; ++k) {
            n.lo[k] = std::min(n.lo[k], p[k]);
            n.hi[k] = std::max(n.hi[k], p[k]);
          }
        }
    }
    boundary.clear();
    if (last - first <= kLeafFaces) {
      for (std::uint32_t i = first; i < last; ++i) {
        const std::uint32_t* t = triangles_ + 3 * static_cast<std::size_t>(order_[i]);
        for (int c = 0; c < 3; ++c) boundary.emplace_back(t[c], t[(c + 1) % 3]);
      }
      cancel_edges(boundary);
      return index;
    }
    // Median split of the centroids along the longest axis of their box.
    double clo[3] = {INFINITY, INFINITY, INFINITY}, chi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::uint32_t i = first; i < last; ++i)
      for (int k = 0; k < 3; ++k) {
        clo[k] = std::min(clo[k], centroids_[3 * order_[i] + k]);
        chi[k] = std::max(chi[k], centroids_[3 * order_[i] + k]);
      }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
    const std::uint32_t mid = first + (last - first) / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + last,
                     [&](std::uint32_t x, std::uint32_t y) {
                       const double cx = centroids_[3 * x + axis], cy = centroids_[3 * y + axis];
                       return cx != cy ? cx < cy : x < y;
                     });
    std::vector<DirectedEdge> right_boundary;
    build(first, mid, boundary);
    const std::uint32_t right = build(mid, last, right_boundary);
    nodes_[index].right = right;
    boundary.insert(boundary.end(), right_boundary.begin(), right_boundary.end());
    cancel_edges(boundary);
    // The cap: (apex, i, j) for every boundary edge (i, j); its boundary is the node's.
    std::size_t cap_size = 0;
    const std::uint32_t apex = boundary.empty() ? 0 : boundary.front().first;
    for (const auto& [i, j] : boundary) cap_size += (i != apex && j != apex);
    if (cap_size < last - first) {
      Node& n = nodes_[index];
      n.use_cap = true;
      n.cap_first = static_cast<std::uint32_t>(caps_.size() / 3);
      n.cap_count = static_cast<std::uint32_t>(cap_size);
      for (const auto& [i, j] : boundary)
        if (i != apex && j != apex) caps_.insert(caps_.end(), {apex, i, j});
    }
    return index;
  }

  const double* positions_;
  const std::uint32_t* triangles_;
  std::vector<std::uint32_t> order_;
  std::vector<double> centroids_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> caps_;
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
  std::optional<Hierarchy> tree;  // none: brute force
  if (options.hierarchical && face_count > kLeafFaces) tree.emplace(positions, triangles, face_count);

  auto one = [&](std::size_t i) {
    bool near = false;
    const double* q = queries + 3 * i;
    winding[i] = tree ? tree->evaluate(q, near) / kFourPi
                      : winding_number(positions, triangles, face_count, q, &near);
    if (near_surface) near_surface[i] = near ? 1 : 0;
  };

  unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
  threads = std::max(1u, std::min(threads, 64u));
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, (query_count + 255) / 256));
  if (threads <= 1) {
    for (std::size_t i = 0; i < query_count; ++i) one(i);
    return;
  }
  constexpr std::size_t kChunk = 256;
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= query_count) return;
      const std::size_t end = std::min(query_count, begin + kChunk);
      for (std::size_t i = begin; i < end; ++i) one(i);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace silclip
