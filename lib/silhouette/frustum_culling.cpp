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
#include "silhouette/edge_group.h"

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

constexpr unsigned kAllPlanes = 0x1f;

// A double as float, clamped to the finite floats (a cast of a larger value is undefined). Only
// a model or an eye beyond 1e15 of the local frame reaches the clamp, and there the sphere test
// is off (kLargest below).
inline float narrow(double x) {
  constexpr double big = std::numeric_limits<float>::max();
  return static_cast<float>(std::min(big, std::max(-big, x)));
}

// The sphere test runs in float, five planes at once. Its slack per plane is kSlack·(extent +
// |d|): the float rounding of the plane's coefficients and of its evaluation at a centre of
// magnitude <= extent, and the double rounding of the segment test's evaluation at an endpoint,
// stay below 1e-6·(extent + |d|) (docs/correctness.md, "Frustum culling is exact"); ten times
// that is left. Outside [kSmallest, kLargest] (extent and |d| together) floats would lose the
// argument to underflow or overflow, and the traversal culls nothing (every sphere crosses).
constexpr double kSlack = 1e-5;
constexpr double kSmallest = 1e-15, kLargest = 1e15;

// The frustum's planes as the sphere test reads them: lane k of the two halves is plane k
// (lanes 5–7 repeat plane 4 and are masked off).
struct FloatPlanes {
  alignas(16) float x[8], y[8], z[8], d[8], slack[8];
  bool usable = true;
};

FloatPlanes float_planes(const ViewFrustum& f, double extent) {
  FloatPlanes p{};
  for (int k = 0; k < 8; ++k) {
    const double* pl = f.plane[k < 5 ? k : 4];
    p.x[k] = narrow(pl[0]);
    p.y[k] = narrow(pl[1]);
    p.z[k] = narrow(pl[2]);
    p.d[k] = narrow(pl[3]);
    const double scale = extent + std::fabs(pl[3]);
    p.usable &= scale >= kSmallest && scale <= kLargest;
    p.slack[k] = narrow(kSlack * scale);
  }
  return p;
}

// A sphere (x, y, z, r) against the five planes: returns the planes it lies wholly outside of
// (bit k: plane k; any bit culls); *crossing gets the planes it may cross (bit k clear: every
// point of the sphere is inside plane k by more than the slack, so every endpoint in it has a
// segment-test value > 0 there). An empty sphere (r < 0) is outside.
inline unsigned sphere_outside(const FloatPlanes& p, const float* sp, unsigned* crossing) {
#if defined(__SSE2__)
  const __m128 cx = _mm_set1_ps(sp[0]), cy = _mm_set1_ps(sp[1]), cz = _mm_set1_ps(sp[2]), r = _mm_set1_ps(sp[3]);
  unsigned out = 0, cross = 0;
  for (int h = 0; h < 2; ++h) {
    __m128 v = _mm_mul_ps(_mm_load_ps(p.x + 4 * h), cx);
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p.y + 4 * h), cy));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p.z + 4 * h), cz));
    v = _mm_add_ps(v, _mm_load_ps(p.d + 4 * h));
    const __m128 reach = _mm_add_ps(r, _mm_load_ps(p.slack + 4 * h));
    out |= static_cast<unsigned>(_mm_movemask_ps(_mm_cmplt_ps(v, _mm_sub_ps(_mm_setzero_ps(), reach)))) << (4 * h);
    cross |= static_cast<unsigned>(_mm_movemask_ps(_mm_cmpngt_ps(v, reach))) << (4 * h);
  }
  *crossing = cross & kAllPlanes;
  return (out & kAllPlanes) | static_cast<unsigned>(sp[3] < 0.0f);
#else
  unsigned out = 0, cross = 0;
  for (int k = 0; k < 5; ++k) {
    const float v = ((p.x[k] * sp[0] + p.y[k] * sp[1]) + p.z[k] * sp[2]) + p.d[k], reach = sp[3] + p.slack[k];
    out |= static_cast<unsigned>(v < -reach) << k;
    cross |= static_cast<unsigned>(!(v > reach)) << k;
  }
  *crossing = cross;
  return out | static_cast<unsigned>(sp[3] < 0.0f);
#endif
}

// segment_in_frustum over the planes of `planes` (bit k: plane k) alone. A plane left out at
// whose value both endpoints are >= 0 changes nothing in the full test (it neither rejects nor
// clips, and the interval's ends are a max and a min, which do not depend on the order), so
// for such planes this is segment_in_frustum bit for bit.
inline bool segment_in_planes(const ViewFrustum& f, unsigned planes, const double a[3], const double b[3]) {
  double t0 = 0, t1 = 1;
  for (unsigned m = planes; m; m &= m - 1) {
    const double* pl = f.plane[__builtin_ctz(m)];
    const double va = plane_value(pl, a), vb = plane_value(pl, b);
    if (va < 0 && vb < 0) return false;  // the rejection the sphere test implies
    // Liang–Barsky: a plane with one endpoint outside cuts [0, 1] at t = va / (va − vb).
    if (va < 0)
      t0 = std::max(t0, va / (va - vb));
    else if (vb < 0)
      t1 = std::min(t1, va / (va - vb));
  }
  return t0 <= t1;
}

// The stream's nodes in order: unit offset, own lanes.
struct NodeRecord {
  std::size_t unit;
  std::uint32_t first_edge, edge_count;
};

// The sphere (x, y, z, r) about the box centre, rounded to float, of the endpoints of the lanes
// that each_lane(fn) hands to fn: every endpoint within r of the stored centre. No lane: r = −1.
template <class EachLane>
void bounding_sphere(const FlatForest& forest, const RawMesh& mesh, const double centre[3], EachLane&& each_lane,
                     float* sp) {
  auto each_point = [&](auto&& fn) {
    each_lane([&](std::size_t l) {
      for (int s = 0; s < 2; ++s) {
        double p[3];
        local_point(mesh, centre, forest.edge_vertices[2 * l + s], p);
        fn(p);
      }
    });
  };
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  bool any = false;
  each_point([&](const double* p) {
    any = true;
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  });
  if (!any) {
    sp[0] = sp[1] = sp[2] = 0.0f;
    sp[3] = -1.0f;
    return;
  }
  double c[3];
  for (int k = 0; k < 3; ++k) {
    sp[k] = narrow(0.5 * lo[k] + 0.5 * hi[k]);
    c[k] = sp[k];  // the centre as stored
  }
  double d2 = 0;
  each_point([&](const double* p) {
    const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
    d2 = std::max(d2, dx * dx + dy * dy + dz * dz);
  });
  // The computed distance is within a few ulps of the true one; 1e-6 relative, then rounded up
  // to the next float, covers it with room to spare.
  sp[3] = std::nextafter(narrow(std::sqrt(d2) * (1.0 + 1e-6)), std::numeric_limits<float>::infinity());
}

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
  return segment_in_planes(f, kAllPlanes, a, b);
}

FrustumBounds build_frustum_bounds(const FlatForest& forest, const RawMesh& mesh, const double centre[3],
                                   unsigned threads, const std::vector<std::uint32_t>& chunk_roots) {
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
  out.nodes.assign(nn, FrustumNodeBounds{});
  // The subtree of ordinal i ends at the ordinal whose unit offset is its skip.
  for (std::size_t i = 0; i < nn; ++i) {
    const std::size_t skip = forest.node_at(nodes[i].unit).skip;
    const auto end = std::lower_bound(nodes.begin() + static_cast<std::ptrdiff_t>(i), nodes.end(), skip,
                                      [](const NodeRecord& r, std::size_t s) { return r.unit < s; });
    out.nodes[i].subtree_nodes = static_cast<std::uint32_t>(end - nodes.begin() - static_cast<std::ptrdiff_t>(i));
    FrustumNodeBounds& b = out.nodes[i];
    const StreamNode& n = forest.node_at(nodes[i].unit);
    b.unit = static_cast<std::uint32_t>(nodes[i].unit);
    b.first_edge = n.first_edge;
    b.edge_count = n.edge_count;
    for (int k = 0; k < 3; ++k) {
      b.front_apex[k] = n.front_apex[k];
      b.back_apex[k] = n.back_apex[k];
      b.scaled_axis[k] = n.scaled_axis[k];
    }
  }
  out.group_spheres.assign(forest.edge_vertices.size() / 2, 0.0f);  // 4 floats per group of 4 lanes
  std::vector<double> reach(nn, 0.0);
  parallel_for(nn, chunked_options(threads, nullptr, 64), [&](std::size_t i) {
    // Own lanes only: a node's padding lanes hold no edge.
    auto own_lanes = [&](std::size_t begin, std::size_t end) {
      return [&nodes, begin, end](auto&& fn) {
        for (std::size_t j = begin; j < end; ++j)
          for (std::size_t l = nodes[j].first_edge; l < std::size_t{nodes[j].first_edge} + nodes[j].edge_count; ++l) fn(l);
      };
    };
    FrustumNodeBounds& b = out.nodes[i];
    bounding_sphere(forest, mesh, centre, own_lanes(i, i + b.subtree_nodes), b.sphere);
    bounding_sphere(forest, mesh, centre, own_lanes(i, i + 1), b.own_sphere);
    const std::size_t g0 = nodes[i].first_edge / kGroupLanes;
    for (std::uint32_t j = 0; j < edge_groups(nodes[i].edge_count); ++j) {
      const std::size_t begin = nodes[i].first_edge + std::size_t{kGroupLanes} * j;
      const std::size_t end = std::min<std::size_t>(begin + kGroupLanes, std::size_t{nodes[i].first_edge} + nodes[i].edge_count);
      bounding_sphere(forest, mesh, centre, [begin, end](auto&& fn) { for (std::size_t l = begin; l < end; ++l) fn(l); },
                      &out.group_spheres[4 * (g0 + j)]);
    }
    auto reach_of = [](const float* sp) {
      const double c[3] = {sp[0], sp[1], sp[2]};
      return sp[3] < 0 ? 0.0 : std::sqrt(dot3(c, c)) + sp[3];
    };
    reach[i] = std::max(reach_of(b.sphere), reach_of(b.own_sphere));
    for (std::uint32_t j = 0; j < edge_groups(nodes[i].edge_count); ++j)
      reach[i] = std::max(reach[i], reach_of(&out.group_spheres[4 * (g0 + j)]));
  });
  for (double x : reach) out.extent = std::max(out.extent, x);
  if (chunk_roots.empty()) return out;
  // The chunk records: the roots' ordinals, then each chunk's run of them.
  std::vector<std::size_t> root_ordinal;
  for (std::size_t i = 0; i < nn; i += out.nodes[i].subtree_nodes) root_ordinal.push_back(i);
  const std::size_t nr = root_ordinal.size();
  for (std::size_t c = 0; c + 1 < chunk_roots.size(); ++c)
    if (chunk_roots[c] > chunk_roots[c + 1])
      throw std::invalid_argument("build_frustum_bounds: the chunks' root offsets decrease");
  if (chunk_roots.size() < 2 || chunk_roots.front() != 0 || chunk_roots.back() != nr)
    throw std::invalid_argument("build_frustum_bounds: the chunks do not cover the forest's " + std::to_string(nr) + " roots");
  root_ordinal.push_back(nn);
  out.chunks.assign(chunk_roots.size() - 1, FrustumChunkBounds{});
  for (std::size_t c = 0; c < out.chunks.size(); ++c) {
    FrustumChunkBounds& ch = out.chunks[c];
    ch.first_node = static_cast<std::uint32_t>(root_ordinal[chunk_roots[c]]);
    ch.nodes = static_cast<std::uint32_t>(root_ordinal[chunk_roots[c + 1]] - ch.first_node);
  }
  parallel_for(out.chunks.size(), chunked_options(threads, nullptr, 1), [&](std::size_t c) {
    const std::size_t begin = out.chunks[c].first_node, end = begin + out.chunks[c].nodes;
    bounding_sphere(forest, mesh, centre, [&nodes, begin, end](auto&& fn) {
      for (std::size_t j = begin; j < end; ++j)
        for (std::size_t l = nodes[j].first_edge; l < std::size_t{nodes[j].first_edge} + nodes[j].edge_count; ++l) fn(l);
    }, out.chunks[c].sphere);
  });
  for (const FrustumChunkBounds& ch : out.chunks)
    if (ch.sphere[3] >= 0) {
      const double c[3] = {ch.sphere[0], ch.sphere[1], ch.sphere[2]};
      out.extent = std::max(out.extent, std::sqrt(dot3(c, c)) + ch.sphere[3]);
    }
  return out;
}

std::size_t extract_silhouette_in_frustum(const FlatForest& forest, const FrustumBounds& bounds,
                                          const ViewFrustum& frustum, const RawMesh& mesh, const double centre[3],
                                          const float eye[3], std::uint64_t* out, ExtractionStats* stats,
                                          FrustumCullStats* cull) {
  if (bounds.nodes.size() != forest.nodes || bounds.group_spheres.size() != forest.edge_vertices.size() / 2 ||
      (!bounds.chunks.empty() && std::size_t{bounds.chunks.back().first_node} + bounds.chunks.back().nodes != forest.nodes))
    throw std::invalid_argument("extract_silhouette_in_frustum: the bounds are not this forest's");
  const FloatPlanes planes = float_planes(frustum, bounds.extent);
  const StreamUnit* s = forest.stream.data();
  const std::uint32_t* ev = forest.edge_vertices.data();
  const FrustumNodeBounds* nb = bounds.nodes.data();
  const float* group_spheres = bounds.group_spheres.data();
  const std::size_t nn = forest.nodes;
  std::size_t count = 0, tested_nodes = 0, tested_edges = 0, culled_subtrees = 0, culled_nodes = 0, segment_tests = 0,
              culled_chunks = 0;
  // Chunk by chunk (one range over every ordinal without chunk records), then by ordinal over
  // the side records: the stream is read only for the groups classified.
  const std::size_t ranges = bounds.chunks.empty() ? 1 : bounds.chunks.size();
  for (std::size_t r = 0; r < ranges; ++r) {
    std::size_t i = 0, stop = nn;
    if (!bounds.chunks.empty()) {
      const FrustumChunkBounds& ch = bounds.chunks[r];
      unsigned crossing = kAllPlanes;
      if (planes.usable && sphere_outside(planes, ch.sphere, &crossing)) {
        ++culled_chunks;
        culled_nodes += ch.nodes;
        continue;
      }
      i = ch.first_node;
      stop = i + ch.nodes;
    }
    while (i < stop) {
      ++tested_nodes;
      const FrustumNodeBounds& b = nb[i];
      const std::size_t after = i + b.subtree_nodes;
      unsigned crossing = kAllPlanes;
      if (planes.usable && sphere_outside(planes, b.sphere, &crossing)) {
        ++culled_subtrees;
        culled_nodes += b.subtree_nodes;
        i = after;
        continue;
      }
      // The cones (the record's own floats, copied): inside either, no silhouette edge below.
      const bool in_front = in_anchored_cone(b.front_apex, b.scaled_axis, eye, 1.0f);
      const bool in_back = in_anchored_cone(b.back_apex, b.scaled_axis, eye, -1.0f);
      if (in_front | in_back) {
        i = after;
        continue;
      }
      // The node's own edges: their own sphere may be outside where the subtree's is not.
      unsigned own = crossing;
      if (crossing && planes.usable && sphere_outside(planes, b.own_sphere, &own)) {
        ++i;
        continue;
      }
      const std::uint32_t groups = edge_groups(b.edge_count);
      const std::uint32_t* v = ev + 2 * static_cast<std::size_t>(b.first_edge);
      const StreamUnit* g = s + b.unit + 3;  // the groups after the node's record
      tested_edges += b.edge_count;
      if (!own) {
        // Inside the frustum: the node's edges as extract_silhouette takes them.
        for (std::uint32_t j = 0; j < groups; ++j, v += 2 * kGroupLanes, g += 8) {
          const edge_group::GroupFacing f =
              edge_group::classify_group(*std::launder(reinterpret_cast<const StreamEdgeGroup*>(g)), eye);
          edge_group::emit_group(v, f.left, f.left ^ f.right, out, count);
        }
        ++i;
        continue;
      }
      // Crossing the frustum's boundary: group by group, a group's sphere may be outside; the
      // edges found where it crosses a plane are kept when they meet the frustum (the planes the
      // sphere crosses suffice: segment_in_planes).
      const float* gs = group_spheres + b.first_edge;  // 4 floats per group, groups at lane / 4
      for (std::uint32_t j = 0; j < groups; ++j, v += 2 * kGroupLanes, g += 8) {
        unsigned crossing_group = own;
        if (planes.usable && sphere_outside(planes, gs + 4 * j, &crossing_group)) {
          tested_edges -= std::min<std::size_t>(kGroupLanes, b.edge_count - kGroupLanes * j);
          continue;
        }
        const edge_group::GroupFacing f =
            edge_group::classify_group(*std::launder(reinterpret_cast<const StreamEdgeGroup*>(g)), eye);
        const std::size_t from = count;
        edge_group::emit_group(v, f.left, f.left ^ f.right, out, count);
        if (crossing_group && from < count) {
          std::size_t kept = from;
          for (std::size_t e = from; e < count; ++e) {
            double a[3], b[3];
            local_point(mesh, centre, directed_source(out[e]), a);
            local_point(mesh, centre, directed_target(out[e]), b);
            if (segment_in_planes(frustum, crossing_group, a, b)) out[kept++] = out[e];
          }
          segment_tests += count - from;
          count = kept;
        }
      }
      ++i;
    }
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
    cull->culled_chunks = culled_chunks;
  }
  return count;
}

}  // namespace silclip
