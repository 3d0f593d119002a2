// The collapse loop of the progressive hull (paper §3): a priority queue of edge collapses by
// volume increase, each placed by the LP (hull_placement.h), checked, applied on OpenMesh and
// recorded for the flat sequence.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>

#include "geom/robust_predicates.h"
#include "geom/triangle_triangle.h"
#include "geom/parallel_for.h"
#include "geom/face_bvh.h"
#include "hull/hull_placement.h"
#include "hull/progressive_hull.h"
#include "core/input_error.h"
#include "mesh/tri_mesh.h"

namespace silclip {

struct HullBuilder {
  TriMesh m;
  const HullOptions& opt;
  HullBuildStats& stats;
  std::vector<CollapseRecord>& records;
  std::vector<std::uint32_t>& changed;

  struct Entry {
    double cost;
    std::uint32_t halfedge, stamp;
    bool operator<(const Entry& o) const {  // min-heap on cost; ties by halfedge for determinism
      return cost != o.cost ? cost > o.cost : halfedge > o.halfedge;
    }
  };
  std::priority_queue<Entry> heap;
  std::vector<std::uint32_t> stamp;  // per edge
  // Per edge: its neighbourhood changed since its last evaluation. Such an edge is re-evaluated
  // only when it reaches the top of the queue (a stale entry is re-evaluated and pushed again
  // instead of being collapsed): most changed edges never get there before changing again. On
  // the bunny this halves the LP solves against re-evaluating every changed edge at once, and
  // the hull is as tight (volume ratio 1.1011 against 1.1021 at 500 faces).
  std::vector<std::uint8_t> dirty;
  std::vector<std::uint8_t> queued;  // per edge: it has a current entry in the heap

  // The neighbourhood of e changed. An edge waiting in the queue is re-evaluated when it
  // reaches the top; one that is not in the queue (its last evaluation refused it) is evaluated
  // now, since the change may have made it valid.
  void touch(TriMesh::EdgeHandle e) {
    if (m.status(e).deleted()) return;
    if (queued[e.idx()]) dirty[e.idx()] = 1;
    else evaluate(e);
  }
  std::vector<double> placed;        // per edge: 3 doubles (the position of the last evaluation)

  // One collapse's neighbourhood (no allocation in the loop once grown); one per thread when
  // the initial placements are computed in parallel.
  // Flat arrays, grown and never shrunk; the first n_old / n_new faces are the current ones.
  struct Scratch {
    std::vector<double> old_faces;                // 9 per face of F^{i+1}
    std::vector<TriMesh::FaceHandle> old_handles;  // 1 per face of F^{i+1}
    std::vector<double> new_faces;                // 6 per face of F^i: (q, r), the face is (v, q, r)
    std::vector<std::uint32_t> new_ids;           // 3 vertex ids per new face (the merged vertex is `to`)
    std::size_t n_old = 0, n_new = 0;
    double longest_edge = 0;                      // the longest edge at from or to
    void grow(std::size_t faces) {
      old_faces.resize(9 * faces);
      old_handles.resize(faces);
      new_faces.resize(6 * faces);
      new_ids.resize(3 * faces);
    }
  };
  Scratch scratch;

  HullBuilder(const RawMesh& raw, const HullOptions& o, HullBuildStats& s, std::vector<CollapseRecord>& r,
              std::vector<std::uint32_t>& c)
      : m(to_trimesh(raw)), opt(o), stats(s), records(r), changed(c) {
    m.request_vertex_status();
    m.request_edge_status();
    m.request_face_status();
  }

  // Gathers F^{i+1} (faces around from and to) and F^i (those not on the edge, with `from`
  // replaced by the merged vertex) for halfedge h: from → to, and the longest edge at either
  // endpoint (the box's scale). Walks the half-edges directly, in the order of OpenMesh's
  // voh_range (h0 = halfedge_handle(vh), then next(opposite(·))), without the circulators'
  // per-step checks: with the LP, this runs ~250,000 times on the bunny.
  void gather(TriMesh::HalfedgeHandle h, Scratch& sc) const {
    const auto from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
    std::size_t n_old = 0, n_new = 0;
    double l2 = 0;
    // Each face around vh is (vh, q, r) for an outgoing half-edge vh→q and its successor q→r,
    // counter-clockwise. Faces around both endpoints are taken once, from `to`.
    for (auto vh : {to, from}) {
      const auto other = vh == to ? from : to;
      const auto h0 = m.halfedge_handle(vh);
      if (!h0.is_valid()) continue;
      const auto& pv = m.point(vh);
      auto hv = h0;
      do {
        const auto q = m.to_vertex_handle(hv);
        const auto next = m.next_halfedge_handle(hv);
        const auto fh = m.face_handle(hv);
        const auto& pq = m.point(q);
        l2 = std::max(l2, (pq - pv).sqrnorm());
        hv = m.next_halfedge_handle(m.opposite_halfedge_handle(hv));
        if (!fh.is_valid()) continue;
        const auto r = m.to_vertex_handle(next);
        const bool on_edge = q == other || r == other;
        if (vh == from && on_edge) continue;
        const auto& pr = m.point(r);
        if (n_old == sc.old_handles.size()) sc.grow(std::max<std::size_t>(32, 2 * n_old));
        sc.old_handles[n_old] = fh;
        double* o = &sc.old_faces[9 * n_old++];
        for (int k = 0; k < 3; ++k) o[k] = pv[k], o[3 + k] = pq[k], o[6 + k] = pr[k];
        if (on_edge) continue;  // vanishes with the edge
        double* n = &sc.new_faces[6 * n_new];
        for (int k = 0; k < 3; ++k) n[k] = pq[k], n[3 + k] = pr[k];
        std::uint32_t* ids = &sc.new_ids[3 * n_new++];
        ids[0] = static_cast<std::uint32_t>(to.idx());
        ids[1] = static_cast<std::uint32_t>(q.idx());
        ids[2] = static_cast<std::uint32_t>(r.idx());
      } while (hv != h0);
    }
    sc.n_old = n_old;
    sc.n_new = n_new;
    sc.longest_edge = std::sqrt(l2);
  }

  // The placement depends only on the neighbourhood, not on which endpoint survives.
  // The placement of edge e's collapse (read-only: safe on several threads, one Scratch each).
  // The link condition is checked when the collapse comes up (it can change meanwhile), and
  // there either direction may be taken: the placement does not depend on it.
  Placement place(TriMesh::EdgeHandle e, Scratch& sc) const {
    const auto h = m.halfedge_handle(e, 0);
    gather(h, sc);
    const auto a = m.point(m.from_vertex_handle(h)), b = m.point(m.to_vertex_handle(h));
    const double pa[3] = {a[0], a[1], a[2]}, pb[3] = {b[0], b[1], b[2]};
    return place_hull_vertex(sc.old_faces.data(), sc.n_old, sc.new_faces.data(), sc.n_new, pa, pb,
                             opt.box_edge_lengths * sc.longest_edge);
  }

  // Records a placement: queued when valid, counted by reason when not.
  void enqueue(TriMesh::EdgeHandle e, const Placement& p) {
    const std::uint32_t s = ++stamp[e.idx()];
    dirty[e.idx()] = 0;
    queued[e.idx()] = 0;
    ++stats.evaluations;
    switch (p.status) {
      case PlacementStatus::kOk: break;
      case PlacementStatus::kInfeasible: ++stats.refused.infeasible; return;
      case PlacementStatus::kBoxLimited: ++stats.refused.box_limited; return;
      case PlacementStatus::kRounding: ++stats.refused.rounding; return;
      case PlacementStatus::kTooLarge: ++stats.refused.valence; return;
    }
    std::copy(p.v, p.v + 3, &placed[3 * e.idx()]);
    heap.push({std::max(0.0, p.volume_increase), static_cast<std::uint32_t>(m.halfedge_handle(e, 0).idx()), s});
    queued[e.idx()] = 1;
  }

  void evaluate(TriMesh::EdgeHandle e) { enqueue(e, place(e, scratch)); }

  // The first placement of every edge, on all cores: half of all placements of a build happen
  // here, and they only read the mesh.
  void evaluate_all() {
    const std::size_t ne = m.n_edges();
    std::vector<Placement> initial(ne);
    ParallelOptions parallel;
    parallel.chunk = 256;
    parallel.min_per_worker = 2048;  // below 4096 edges: on this thread alone
    parallel.cancel = opt.cancel;
    std::vector<Scratch> scratches(parallel_workers(ne, parallel));
    parallel_for_workers(ne, parallel, [&](std::size_t i, unsigned worker) {
      initial[i] = place(TriMesh::EdgeHandle(static_cast<int>(i)), worker == 0 ? scratch : scratches[worker]);
    });
    for (std::size_t i = 0; i < ne; ++i) enqueue(TriMesh::EdgeHandle(static_cast<int>(i)), initial[i]);
  }

  // The checks that are only worth making for the collapse about to happen.
  bool acceptable(TriMesh::HalfedgeHandle h, const double v[3]) {
    const auto from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
    Scratch& sc = scratch;
    gather(h, sc);
    const std::size_t nnew = sc.n_new;
    if (opt.max_valence) {
      const std::size_t valence = m.valence(from) + m.valence(to) - 2;
      if (valence > opt.max_valence) return ++stats.refused.valence, false;
    }
    // New faces must not be degenerate (collinear corners, exactly).
    for (std::size_t f = 0; f < nnew; ++f)
      if (collinear3d(v, &sc.new_faces[6 * f], &sc.new_faces[6 * f + 3])) return ++stats.refused.degenerate, false;
    if (opt.max_normal_change_deg > 0) {
      const double cos_limit = std::cos(opt.max_normal_change_deg * M_PI / 180.0);
      // F^i lists the survivors in the order gather met them; pair each with its old face.
      std::size_t k = 0;
      for (std::size_t f = 0; f < sc.n_old; ++f) {
        const double* t = &sc.old_faces[9 * f];
        bool vanishes = false;
        bool has_from = false, has_to = false;
        for (auto w : m.fv_range(sc.old_handles[f])) has_from |= w == from, has_to |= w == to;
        vanishes = has_from && has_to;
        if (vanishes) continue;
        const double* q = &sc.new_faces[6 * k], *r = &sc.new_faces[6 * k + 3];
        ++k;
        const TriMesh::Point n0 = (TriMesh::Point(t[3], t[4], t[5]) - TriMesh::Point(t[0], t[1], t[2])) %
                                  (TriMesh::Point(t[6], t[7], t[8]) - TriMesh::Point(t[0], t[1], t[2]));
        const TriMesh::Point n1 = (TriMesh::Point(q[0], q[1], q[2]) - TriMesh::Point(v[0], v[1], v[2])) %
                                  (TriMesh::Point(r[0], r[1], r[2]) - TriMesh::Point(v[0], v[1], v[2]));
        const double d = n0.norm() * n1.norm();
        if (d > 0 && (n0 | n1) < cos_limit * d) return ++stats.refused.normal_change, false;
      }
    }
    if (!opt.check_intersections) return true;
    // New faces against each other (mesh-aware: shared corners are not contacts) and against
    // every other face touching the 1-ring of the edge (the faces they could now cut through).
    // Each new face's plane once for all the pairs it is in (see separated_by_plane).
    new_planes.resize(nnew);
    for (std::size_t f = 0; f < nnew; ++f)
      new_planes[f] = Orient3dPlane(v, &sc.new_faces[6 * f], &sc.new_faces[6 * f + 3]);
    for (std::size_t f = 0; f < nnew; ++f)
      for (std::size_t g = f + 1; g < nnew; ++g)
        if (!separated_by_plane(new_planes[f], &sc.new_ids[3 * f], new_planes[g], &sc.new_ids[3 * g]) &&
            mesh_triangles_intersect(v, &sc.new_faces[6 * f], &sc.new_faces[6 * f + 3], &sc.new_ids[3 * f], v,
                                     &sc.new_faces[6 * g], &sc.new_faces[6 * g + 3], &sc.new_ids[3 * g]))
          return ++stats.refused.intersection, false;
    // Against every other face of the current mesh (the face hierarchy, refitted in place as the
    // mesh is coarsened: geom/face_bvh.h), except those of F^{i+1},
    // which the collapse replaces.
    ++patch_mark;
    for (std::size_t f = 0; f < sc.n_old; ++f) in_patch[sc.old_handles[f].idx()] = patch_mark;
    // One traversal with the union of the new faces' boxes; each face found is then tested
    // against the new faces whose own boxes it overlaps.
    new_boxes.resize(6 * nnew);
    double lo[3] = {v[0], v[1], v[2]}, hi[3] = {v[0], v[1], v[2]};
    for (std::size_t f = 0; f < nnew; ++f) {
      const double* q = &sc.new_faces[6 * f];
      const double* r = &sc.new_faces[6 * f + 3];
      double* bx = &new_boxes[6 * f];
      for (int k = 0; k < 3; ++k) {
        bx[k] = std::min({v[k], q[k], r[k]});
        bx[3 + k] = std::max({v[k], q[k], r[k]});
        lo[k] = std::min(lo[k], bx[k]);
        hi[k] = std::max(hi[k], bx[3 + k]);
      }
    }
    auto hits = [&](std::uint32_t g, const double* gb) {  // gb: g's box in the tree
      if (in_patch[g] == patch_mark) return false;  // dead faces have empty boxes in the tree
      std::uint32_t ids[3];
      double p[9];
      Orient3dPlane g_plane;
      bool loaded = false;
      for (std::size_t f = 0; f < nnew; ++f) {
        const double* bx = &new_boxes[6 * f];
        if (bx[0] > gb[3] || bx[3] < gb[0] || bx[1] > gb[4] || bx[4] < gb[1] || bx[2] > gb[5] || bx[5] < gb[2]) continue;
        if (!loaded) {
          const std::uint32_t* fv = &face_vertices[3 * std::size_t{g}];
          for (int k = 0; k < 3; ++k) {
            const auto& pt = m.point(TriMesh::VertexHandle(static_cast<int>(fv[k])));
            ids[k] = fv[k];
            p[3 * k] = pt[0], p[3 * k + 1] = pt[1], p[3 * k + 2] = pt[2];
          }
          g_plane = Orient3dPlane(p, p + 3, p + 6);
          loaded = true;
        }
        const double* fq = &sc.new_faces[6 * f];
        const double* fr = &sc.new_faces[6 * f + 3];
        if (separated_by_plane(new_planes[f], &sc.new_ids[3 * f], g_plane, ids)) continue;
        if (mesh_triangles_intersect(v, fq, fr, &sc.new_ids[3 * f], p, p + 3, p + 6, ids)) return true;
      }
      return false;
    };
    if (!tree.query_box(lo, hi, [&](std::uint32_t g, const double* gb) { return !hits(g, gb); }))
      return ++stats.refused.intersection, false;
    return true;
  }

  // A quick exact proof that new face (v, q, r) and face g (corners p[0..8], vertex ids) meet
  // at most in what they share, by one plane: g's corners that f does not share all strictly on
  // one side of f's plane (then g meets that plane only in the shared corners), or the same with
  // the roles swapped. Most candidate pairs are neighbours across the patch boundary, and this
  // settles them with two or three filtered orient3d instead of the full mesh-aware test.
  // The planes are given as Orient3dPlane (corners in order: f = (v, q, r), g = (p0, p1, p2)):
  // each side test is the exact orient3d, its floating-point filter with the plane's half
  // computed once per face instead of once per pair.
  static bool separated_by_plane(const Orient3dPlane& f, const std::uint32_t f_ids[3], const Orient3dPlane& g,
                                 const std::uint32_t g_ids[3]) {
    auto one_side = [](const Orient3dPlane& t, const std::uint32_t t_ids[3], const Orient3dPlane& o,
                       const std::uint32_t o_ids[3]) {
      const double* oc[3] = {o.a, o.b, o.c};
      int side = 0;
      for (int k = 0; k < 3; ++k) {
        if (o_ids[k] == t_ids[0] || o_ids[k] == t_ids[1] || o_ids[k] == t_ids[2]) continue;  // shared
        const int s = t.side(oc[k]);
        if (s == 0 || (side != 0 && s != side)) return false;
        side = s;
      }
      return side != 0;
    };
    return one_side(f, f_ids, g, g_ids) || one_side(g, g_ids, f, f_ids);
  }

  // Global intersection index: the live faces' boxes, refitted in place (geom/face_bvh.h).
  FaceBvh tree;
  std::size_t tree_faces = 0;  // faces indexed at the last rebuild
  std::vector<double> new_boxes;        // scratch: 6 per new face of the collapse being checked
  std::vector<Orient3dPlane> new_planes;  // scratch: the plane of each new face
  std::vector<std::uint32_t> in_patch;  // per face id: patch_mark when in the current F^{i+1}
  std::uint32_t patch_mark = 0;
  std::size_t live_faces = 0;
  // Per face id: its corners in the order halfedge_handle(f), next, next gives them, kept for
  // the faces a collapse changes. The intersection test reads a face's corners from here with
  // one load instead of three dependent loads through the half-edges: at a million faces those
  // were the build's largest cost (cache misses in the hierarchy's callback).
  std::vector<std::uint32_t> face_vertices;

  void store_face_vertices(TriMesh::FaceHandle fh) {
    auto hg = m.halfedge_handle(fh);
    std::uint32_t* fv = &face_vertices[3 * static_cast<std::size_t>(fh.idx())];
    for (int k = 0; k < 3; ++k, hg = m.next_halfedge_handle(hg)) fv[k] = static_cast<std::uint32_t>(m.to_vertex_handle(hg).idx());
  }

  void face_box(TriMesh::FaceHandle fh, double lo[3], double hi[3]) const {
    for (int k = 0; k < 3; ++k) lo[k] = HUGE_VAL, hi[k] = -HUGE_VAL;
    for (auto w : m.fv_range(fh)) {
      const auto& p = m.point(w);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    }
  }

  void rebuild_tree() {
    std::vector<std::uint32_t> ids;
    ids.reserve(live_faces);
    for (auto fh : m.faces())
      if (!m.status(fh).deleted()) ids.push_back(static_cast<std::uint32_t>(fh.idx()));
    FaceBvhOptions options;  // leaves of 4 faces
    options.refit = true;
    options.cancel = opt.cancel;
    tree.build_with(
        ids.size(), ids.data(),
        [&](std::uint32_t i, double lo[3], double hi[3]) { face_box(TriMesh::FaceHandle(static_cast<int>(ids[i])), lo, hi); },
        options);
    tree_faces = ids.size();
  }


  void collapse(TriMesh::HalfedgeHandle h, const double v[3], double cost) {
    const auto from = m.from_vertex_handle(h), to = m.to_vertex_handle(h);
    CollapseRecord r;
    r.from = static_cast<std::uint32_t>(from.idx());
    r.to = static_cast<std::uint32_t>(to.idx());
    const auto& old = m.point(to);
    for (int k = 0; k < 3; ++k) r.old_position[k] = old[k], r.new_position[k] = v[k];
    r.volume_increase = cost;
    r.changed_begin = static_cast<std::uint32_t>(changed.size());
    int nremoved = 0;
    for (auto fh : m.vf_range(from)) {
      bool has_to = false;
      for (auto w : m.fv_range(fh)) has_to |= w == to;
      if (has_to) {
        if (nremoved < 2) r.removed[nremoved++] = static_cast<std::uint32_t>(fh.idx());
      } else {
        changed.push_back(static_cast<std::uint32_t>(fh.idx()));
      }
    }
    r.changed_end = static_cast<std::uint32_t>(changed.size());
    records.push_back(r);
    m.collapse(h);
    m.set_point(to, TriMesh::Point(v[0], v[1], v[2]));
    ++stats.collapses;
    live_faces -= (r.removed[0] != UINT32_MAX) + (r.removed[1] != UINT32_MAX);
    if (opt.check_intersections) {
      for (std::uint32_t f : r.removed)
        if (f != UINT32_MAX) tree.remove(f);
      for (auto fh : m.vf_range(to)) {
        store_face_vertices(fh);
        double lo[3], hi[3];
        face_box(fh, lo, hi);
        tree.refit(static_cast<std::uint32_t>(fh.idx()), lo, hi);
      }
      // Refitted boxes only grow around the coarsening mesh; rebuild when it has halved.
      if (2 * live_faces < tree_faces && live_faces > 64) rebuild_tree();
    }
    // Every edge with an endpoint in the closed 1-ring of `to` has a new neighbourhood.
    for (auto w : m.vv_range(to))
      for (auto e : m.ve_range(w)) touch(e);
  }

  void run(std::size_t target_faces) {
    stamp.assign(m.n_edges(), 0);
    dirty.assign(m.n_edges(), 0);
    queued.assign(m.n_edges(), 0);
    placed.assign(3 * m.n_edges(), 0.0);
    live_faces = m.n_faces();
    if (opt.check_intersections) {
      in_patch.assign(m.n_faces(), 0);
      face_vertices.assign(3 * m.n_faces(), 0);
      for (auto fh : m.faces()) store_face_vertices(fh);
      rebuild_tree();
    }
    evaluate_all();
    std::size_t faces = m.n_faces();
    const std::size_t start_faces = faces;
    for (std::size_t step = 0; faces > target_faces && !heap.empty(); ++step) {
      if (step % 256 == 0) {
        throw_if_cancelled(opt.cancel);
        // Faces only decrease: the fraction never goes back.
        if (opt.progress && start_faces > target_faces)
          opt.progress(static_cast<double>(start_faces - faces) / static_cast<double>(start_faces - target_faces));
      }
      const Entry top = heap.top();
      heap.pop();
      const auto h = TriMesh::HalfedgeHandle(static_cast<int>(top.halfedge));
      const auto e = m.edge_handle(h);
      if (m.status(e).deleted() || stamp[e.idx()] != top.stamp) continue;  // superseded
      queued[e.idx()] = 0;
      if (dirty[e.idx()]) {
        evaluate(e);
        continue;
      }
      auto hc = h;
      if (!m.is_collapse_ok(hc)) {
        hc = m.opposite_halfedge_handle(h);
        if (!m.is_collapse_ok(hc)) {
          ++stats.refused.link_condition;
          continue;
        }
      }
      const double* v = &placed[3 * e.idx()];
      if (!acceptable(hc, v)) continue;  // re-evaluated when its neighbourhood changes
      const std::size_t removed = m.is_boundary(e) ? 1 : 2;
      collapse(hc, v, top.cost);
      faces -= removed;
    }
  }
};

void build_hull_direction(const RawMesh& raw, const HullOptions& opt, HullBuildStats& stats,
                          std::vector<CollapseRecord>& records, std::vector<std::uint32_t>& changed) {
  const auto t0 = std::chrono::steady_clock::now();
  HullBuilder b(raw, opt, stats, records, changed);
  b.run(opt.target_faces);
  stats.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace silclip
