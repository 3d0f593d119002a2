// silclip — view-frustum culling in the anchored-cone forest (see frustum_culling.h).
#include "silhouette/frustum_culling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/input_error.h"
#include "geom/parallel_for.h"
#include "silhouette/anchored_cones.h"

namespace silclip {

namespace {

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void cross3(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// A plane's value at p, in the one order every test of this file uses.
inline double plane_value(const double* pl, const double* p) { return ((pl[0] * p[0] + pl[1] * p[1]) + pl[2] * p[2]) + pl[3]; }

void set_plane(double* pl, const double n[3], const double eye[3]) {
  const double len = std::sqrt(dot3(n, n));
  for (int k = 0; k < 3; ++k) pl[k] = n[k] / len;
  pl[3] = -dot3(pl, eye);
}

// The relative slack of the sphere test (docs/correctness.md, "Frustum culling is exact"): the
// rounding of a plane's value at a point of magnitude <= extent is below 4·2⁻⁵³·(√3·extent +
// |d|) < 1e-15·(extent + |d|); the test leaves a thousand times that.
constexpr double kSlack = 4e-12;

// Bits q of (left, right): lane q's left / right face is front-facing, each lane evaluated as
// face_front() evaluates it (((a·x + b·y) + c·z) + d > 0 in float, no FMA: the library is built
// with -ffp-contract=off), so the culled traversal classifies every edge as brute force does.
inline void classify_lanes(const StreamEdgeGroup& g, const float eye[3], unsigned* left, unsigned* right) {
#if defined(__SSE2__)
  const __m128 x = _mm_set1_ps(eye[0]), y = _mm_set1_ps(eye[1]), z = _mm_set1_ps(eye[2]), zero = _mm_setzero_ps();
  auto facing = [&](const float (*p)[4]) {
    __m128 v = _mm_mul_ps(_mm_load_ps(p[0]), x);
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p[1]), y));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p[2]), z));
    v = _mm_add_ps(v, _mm_load_ps(p[3]));
    return static_cast<unsigned>(_mm_movemask_ps(_mm_cmpgt_ps(v, zero)));
  };
  *left = facing(g.left);
  *right = facing(g.right);
#else
  *left = *right = 0;
  for (unsigned q = 0; q < kGroupLanes; ++q) {
    const float l[4] = {g.left[0][q], g.left[1][q], g.left[2][q], g.left[3][q]};
    const float r[4] = {g.right[0][q], g.right[1][q], g.right[2][q], g.right[3][q]};
    *left |= static_cast<unsigned>(face_front(l, eye)) << q;
    *right |= static_cast<unsigned>(face_front(r, eye)) << q;
  }
#endif
}

// The stream's nodes in order: unit offset, own lanes.
struct NodeRecord {
  std::size_t unit;
  std::uint32_t first_edge, edge_count;
};

}  // namespace

ViewFrustum make_view_frustum(const double centre[3], const double eye[3], const double target[3], const double up[3],
                              double fov_y_deg, double aspect) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(centre[k]) || !std::isfinite(eye[k]) || !std::isfinite(target[k]) || !std::isfinite(up[k]))
      throw InputError("view frustum: the eye, target, up and centre must be finite");
  if (!(fov_y_deg > 0 && fov_y_deg < 180))
    throw InputError("view frustum: the field of view must be between 0 and 180 degrees, got " + std::to_string(fov_y_deg));
  if (!(aspect > 0) || !std::isfinite(aspect))
    throw InputError("view frustum: the aspect (width / height) must be a positive number");
  double e[3], f[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = eye[k] - centre[k];
    f[k] = (target[k] - centre[k]) - e[k];
  }
  const double fl = std::sqrt(dot3(f, f));
  if (!(fl > 0) || !std::isfinite(fl)) throw InputError("view frustum: the eye is at the target; look at another point");
  for (double& x : f) x /= fl;
  double r[3], u[3];
  cross3(f, up, r);
  const double rl = std::sqrt(dot3(r, r)), ul = std::sqrt(dot3(up, up));
  if (!(rl > 1e-9 * ul) || !(ul > 0)) throw InputError("view frustum: the up direction is along the view direction");
  for (double& x : r) x /= rl;
  cross3(r, f, u);
  const double tan_y = std::tan(0.5 * fov_y_deg * (3.14159265358979323846 / 180.0)), tan_x = tan_y * aspect;
  if (!std::isfinite(tan_x)) throw InputError("view frustum: the aspect is too large for this field of view");
  ViewFrustum out{};
  double n[3];
  // A direction f + x·r + y·u is inside iff |x| <= tan_x and |y| <= tan_y.
  for (int k = 0; k < 3; ++k) n[k] = tan_x * f[k] + r[k];
  set_plane(out.plane[0], n, e);  // left: x >= −tan_x
  for (int k = 0; k < 3; ++k) n[k] = tan_x * f[k] - r[k];
  set_plane(out.plane[1], n, e);  // right: x <= tan_x
  for (int k = 0; k < 3; ++k) n[k] = tan_y * f[k] + u[k];
  set_plane(out.plane[2], n, e);  // bottom: y >= −tan_y
  for (int k = 0; k < 3; ++k) n[k] = tan_y * f[k] - u[k];
  set_plane(out.plane[3], n, e);  // top: y <= tan_y
  set_plane(out.plane[4], f, e);  // near, through the eye
  return out;
}

bool segment_in_frustum(const ViewFrustum& f, const double a[3], const double b[3]) {
  double va[5], vb[5];
  for (int k = 0; k < 5; ++k) {
    va[k] = plane_value(f.plane[k], a);
    vb[k] = plane_value(f.plane[k], b);
    if (va[k] < 0 && vb[k] < 0) return false;  // the rejection the sphere test implies
  }
  // Liang–Barsky: the part of [0, 1] inside every half-space; a plane with one endpoint
  // outside cuts the interval at t = va / (va − vb), which lies in [0, 1].
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 5; ++k) {
    if (va[k] < 0)
      t0 = std::max(t0, va[k] / (va[k] - vb[k]));
    else if (vb[k] < 0)
      t1 = std::min(t1, va[k] / (va[k] - vb[k]));
  }
  return t0 <= t1;
}

FrustumBounds build_frustum_bounds(const FlatForest& forest, const RawMesh& mesh, const double centre[3],
                                   unsigned threads) {
  std::vector<NodeRecord> nodes;
  nodes.reserve(forest.nodes);
  for (std::size_t u = 0; u < forest.stream.size(); u = forest.next_record(u)) {
    const StreamNode& n = forest.node_at(u);
    nodes.push_back({u, n.first_edge, n.edge_count});
  }
  const std::size_t nn = nodes.size(), nv = mesh.vertex_count();
  for (std::uint32_t v : forest.edge_vertices)
    if (v >= nv) throw std::invalid_argument("build_frustum_bounds: the mesh is not the forest's (vertex index out of range)");
  FrustumBounds out;
  out.spheres.assign(4 * nn, 0.0f);
  out.subtree_nodes.assign(nn, 1);
  // The subtree of ordinal i ends at the ordinal whose unit offset is its skip.
  for (std::size_t i = 0; i < nn; ++i) {
    const std::size_t skip = forest.node_at(nodes[i].unit).skip;
    const auto end = std::lower_bound(nodes.begin() + static_cast<std::ptrdiff_t>(i), nodes.end(), skip,
                                      [](const NodeRecord& r, std::size_t s) { return r.unit < s; });
    out.subtree_nodes[i] = static_cast<std::uint32_t>(end - nodes.begin() - static_cast<std::ptrdiff_t>(i));
  }
  std::vector<double> reach(nn, 0.0);
  parallel_for(nn, chunked_options(threads, nullptr, 64), [&](std::size_t i) {
    const std::size_t end = i + out.subtree_nodes[i];
    // The subtree's endpoints: each node's own lanes (its padding lanes hold no edge).
    auto each_point = [&](auto&& fn) {
      for (std::size_t j = i; j < end; ++j)
        for (std::uint32_t l = nodes[j].first_edge; l < nodes[j].first_edge + nodes[j].edge_count; ++l)
          for (int s = 0; s < 2; ++s) {
            double p[3];
            local_point(mesh, centre, forest.edge_vertices[2 * std::size_t{l} + s], p);
            fn(p);
          }
    };
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[1], -lo[2]};
    bool any = false;
    each_point([&](const double* p) {
      any = true;
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    });
    float* sp = &out.spheres[4 * i];
    if (!any) {
      sp[3] = -1.0f;
      return;
    }
    double c[3];
    for (int k = 0; k < 3; ++k) {
      sp[k] = static_cast<float>(0.5 * (lo[k] + hi[k]));
      c[k] = sp[k];  // the centre as stored
    }
    double d2 = 0;
    each_point([&](const double* p) {
      const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
      d2 = std::max(d2, dx * dx + dy * dy + dz * dz);
    });
    // The computed distance is within a few ulps of the true one; 1e-6 relative, then rounded
    // up to the next float, covers it with room to spare.
    const float r = static_cast<float>(std::sqrt(d2) * (1.0 + 1e-6));
    sp[3] = std::nextafter(r, std::numeric_limits<float>::infinity());
    reach[i] = std::sqrt(dot3(c, c)) + sp[3];
  });
  for (double x : reach) out.extent = std::max(out.extent, x);
  return out;
}

std::size_t extract_silhouette_in_frustum(const FlatForest& forest, const FrustumBounds& bounds,
                                          const ViewFrustum& frustum, const RawMesh& mesh, const double centre[3],
                                          const float eye[3], std::uint64_t* out, ExtractionStats* stats,
                                          FrustumCullStats* cull) {
  if (bounds.subtree_nodes.size() != forest.nodes || bounds.spheres.size() != 4 * forest.nodes)
    throw std::invalid_argument("extract_silhouette_in_frustum: the bounds are not this forest's");
  // Per plane, the sphere test's threshold beyond the radius (kSlack above).
  double slack[5];
  for (int k = 0; k < 5; ++k) slack[k] = kSlack * (bounds.extent + std::fabs(frustum.plane[k][3]));
  const StreamUnit* s = forest.stream.data();
  const std::uint32_t* ev = forest.edge_vertices.data();
  const float* spheres = bounds.spheres.data();
  const std::uint32_t* subtree = bounds.subtree_nodes.data();
  const std::size_t size = forest.stream.size();
  std::size_t count = 0, tested_nodes = 0, tested_edges = 0, culled_subtrees = 0, culled_nodes = 0, segment_tests = 0;
  std::size_t u = 0, i = 0;
  while (u < size) {
    const StreamNode& n = *std::launder(reinterpret_cast<const StreamNode*>(s + u));
    __builtin_prefetch(s + n.skip);
    ++tested_nodes;
    const float* sp = spheres + 4 * i;
    const double c[3] = {sp[0], sp[1], sp[2]}, r = sp[3];
    bool outside = r < 0;
    for (int k = 0; k < 5; ++k) outside |= plane_value(frustum.plane[k], c) < -r - slack[k];
    if (outside) {
      ++culled_subtrees;
      culled_nodes += subtree[i];
      i += subtree[i];
      u = n.skip;
      continue;
    }
    const bool in_front = in_anchored_cone(n.front_apex, n.scaled_axis, eye, 1.0f);
    const bool in_back = in_anchored_cone(n.back_apex, n.scaled_axis, eye, -1.0f);
    if (in_front | in_back) {
      i += subtree[i];
      u = n.skip;
      continue;
    }
    const std::uint32_t groups = edge_groups(n.edge_count);
    const std::uint32_t* v = ev + 2 * static_cast<std::size_t>(n.first_edge);
    tested_edges += n.edge_count;
    for (std::uint32_t j = 0; j < groups; ++j, v += 2 * kGroupLanes) {
      unsigned left, right;
      classify_lanes(*std::launder(reinterpret_cast<const StreamEdgeGroup*>(s + u + 3 + 8 * std::size_t{j})), eye, &left,
                     &right);
      for (unsigned sil = left ^ right; sil; sil &= sil - 1) {
        const unsigned q = static_cast<unsigned>(__builtin_ctz(sil));
        const bool forward = (left >> q) & 1u;  // left face front-facing: src -> dst
        const std::uint32_t src = v[2 * q + (forward ? 0 : 1)], dst = v[2 * q + (forward ? 1 : 0)];
        double a[3], b[3];
        local_point(mesh, centre, src, a);
        local_point(mesh, centre, dst, b);
        ++segment_tests;
        if (segment_in_frustum(frustum, a, b)) out[count++] = pack_directed_edge(src, dst);
      }
    }
    u += 3 + 8 * static_cast<std::size_t>(groups);
    ++i;
  }
  if (stats) {
    stats->silhouette_edges = count;
    stats->tested_nodes = tested_nodes;
    stats->tested_edges = tested_edges;
  }
  if (cull) {
    cull->culled_subtrees = culled_subtrees;
    cull->culled_nodes = culled_nodes;
    cull->segment_tests = segment_tests;
  }
  return count;
}

}  // namespace silclip
