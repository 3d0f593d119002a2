// silclip — bottom-up forest construction by a heap of joins (see forest_builder.h).
#include "silhouette/forest_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>

#include "core/input_error.h"
#include "geom/gilbert_closest_point.h"
#include "geom/parallel_for.h"
#include "silhouette/anchored_cones.h"
#include "silhouette/join_heap.h"

namespace silclip {

namespace {

// A bounding cone of unit normals: axis u, half-angle alpha. alpha >= 90° means "no cone"
// (absorbing: every merge with it has none either).
struct NormalCone {
  double u[3] = {0, 0, 1};
  double alpha = M_PI;
};

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

double angle_between(const double* a, const double* b) {
  const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(std::sqrt(dot3(c, c)), dot3(a, b));
}

// The smallest cone containing both (on the sphere, like merging two bounding circles).
NormalCone merge_cones(const NormalCone& a, const NormalCone& b) {
  if (a.alpha >= M_PI / 2 || b.alpha >= M_PI / 2) return NormalCone{};
  const double g = angle_between(a.u, b.u);
  if (g + b.alpha <= a.alpha) return a;
  if (g + a.alpha <= b.alpha) return b;
  NormalCone m;
  m.alpha = 0.5 * (a.alpha + b.alpha + g);
  if (m.alpha >= M_PI / 2) return NormalCone{};
  // Rotate a.u toward b.u by t = m.alpha − a.alpha (0 < t < g, so sin g > 0).
  const double t = m.alpha - a.alpha, sg = std::sin(g);
  const double wa = std::sin(g - t) / sg, wb = std::sin(t) / sg;
  double len = 0;
  for (int k = 0; k < 3; ++k) {
    m.u[k] = wa * a.u[k] + wb * b.u[k];
    len += m.u[k] * m.u[k];
  }
  len = std::sqrt(len);
  for (double& x : m.u) x /= len;
  return m;
}

constexpr int kMaxSupport = 12;

// A node's support set: up to kMaxSupport unit normals, the ones farthest from its axis.
struct Support {
  std::uint8_t n = 0;
  float v[kMaxSupport][3];
};

// The cone of the union of two support sets (Gilbert's axis, largest angle to the union), and
// the union reduced to the kMaxSupport normals farthest from that axis.
NormalCone join_supports(const Support& a, const Support& b, Support* out) {
  double pts[2 * kMaxSupport * 3];
  int n = 0;
  for (const Support* s : {&a, &b})
    for (int i = 0; i < s->n; ++i, ++n)
      for (int k = 0; k < 3; ++k) pts[3 * n + k] = s->v[i][k];
  NormalCone c;
  const GilbertResult g = gilbert_closest_point(pts, static_cast<std::size_t>(n), 0, 32, 1e-9);
  double d[2 * kMaxSupport];
  if (!g.origin_inside) {
    const double len = std::sqrt(dot3(g.x, g.x));
    for (int k = 0; k < 3; ++k) c.u[k] = g.x[k] / len;
    double lo = 1;
    for (int i = 0; i < n; ++i) lo = std::min(lo, d[i] = dot3(&pts[3 * i], c.u));
    c.alpha = lo > 0 ? std::acos(std::min(1.0, lo)) : M_PI;
  }
  if (out) {
    int order[2 * kMaxSupport];
    for (int i = 0; i < n; ++i) order[i] = i;
    if (!g.origin_inside && n > kMaxSupport)
      std::partial_sort(order, order + kMaxSupport, order + n, [&](int x, int y) { return d[x] < d[y]; });
    out->n = static_cast<std::uint8_t>(std::min(n, kMaxSupport));
    for (int i = 0; i < out->n; ++i)
      for (int k = 0; k < 3; ++k) out->v[i][k] = static_cast<float>(pts[3 * order[i] + k]);
  }
  return c;
}

// Far-field probability that an eye is in neither cone (forest_builder.h).
inline double not_culled(const NormalCone& c) { return c.alpha >= M_PI / 2 ? 1.0 : std::sin(c.alpha); }

enum class Join : std::uint8_t { Parent, AdoptAintoB, AdoptBintoA, Merge };

constexpr std::uint32_t kNone = 0xffffffffu;
// A root's stamp is the join that last changed it (0: none yet); a node that is no longer a root
// has kRetired, above every stamp. A candidate pushed at join t is stale once either of its
// roots has a stamp above t.
constexpr std::uint32_t kRetired = 0xffffffffu;
// The tag of a CandidateJoin: op in bits 0–1, bit 2 set for a sampled (exact) candidate, the
// stamp (or, for an exact candidate, the index of its record in Builder::exact) above.
constexpr int kTagShift = 3;
constexpr std::uint64_t kMaxStamp = (std::uint64_t{1} << (32 - kTagShift)) - 1;

inline Join tag_op(std::uint32_t tag) { return static_cast<Join>(tag & 3u); }
inline bool tag_exact(std::uint32_t tag) { return (tag & 4u) != 0; }

// A candidate before it is packed into the heap's 20 bytes.
struct Evaluated {
  double delta;
  Join op;
};

struct Builder {
  const SilhouetteMesh& mesh;
  ForestBuildOptions opt;
  ParallelOptions parallel;
  // Per node (ids: the leaves are the edges, then every parent in the order made).
  std::vector<double> axis;   // 3 per node: the cone's axis
  // What evaluating a candidate reads of a root, in one 32-byte record.
  struct NodeState {
    double alpha;  // the cone's half-angle (>= 90°: none)
    double prob;   // far-field P of the cone
    std::uint32_t edge_count, child_count;
    std::uint32_t slot;   // kNone: a leaf not joined yet
    std::uint32_t stamp;  // see kRetired
  };
  std::vector<NodeState> node;
  std::vector<std::uint32_t> fwd;
  std::vector<float> leaf_normals;  // 6 per edge: its faces' unit normals, as its support set holds them
  std::vector<std::uint32_t> edge_head, edge_tail, next_edge;  // own edges: a list through next_edge (per edge)
  std::vector<std::uint32_t> child_head, child_tail, next_sibling;  // children: a list through next_sibling
  std::vector<std::uint8_t> merged;  // merged into another node: gone from the result
  // Per root that has been joined (leaves have none: their support and neighbours follow from
  // the mesh): its support set and its neighbour list; slots of retired roots are reused.
  struct Slot {
    Support support;
    std::vector<std::uint32_t> nbrs;
    std::vector<QueuedJoin> queue;  // its candidates (join_heap.h), made at its stamp
  };
  std::vector<Slot> slots;
  std::vector<std::uint32_t> free_slots;
  // The candidate graph's leaves: the edges around each vertex (CSR).
  std::vector<std::uint32_t> vstart, vedges;
  // The leaves' first candidates: leaf e's heap is leaf_queue[leaf_off[e], + leaf_len[e]).
  std::vector<QueuedJoin> leaf_queue;
  std::vector<std::size_t> leaf_off;
  std::vector<std::uint32_t> leaf_len;
  JoinHeap heap;  // per root with candidates, its best (a tag_exact entry: a sampled candidate)
  std::size_t queued = 0;  // candidates in the roots' heaps
  std::uint32_t joins = 0;
  ForestBuildStats st;
  // SampledViews: per node its sorted faces and sampled P; the sample eyes (local frame); the
  // records of exact candidates (the stamp they were made at, their joined P).
  std::vector<std::vector<std::uint32_t>> faces;
  std::vector<double> prob_sampled;
  std::vector<float> sample_eyes;
  struct ExactRecord {
    std::uint32_t stamp;
    double p_joined;
  };
  std::vector<ExactRecord> exact;
  // Spatial chunks (spatial_chunks > 1): per edge and per node its chunk.
  bool chunked = false;
  std::size_t chunk_count = 1;
  std::vector<std::uint32_t> edge_chunk, node_chunk;
  // The chunks of forest_builder.h: the edges' midpoints split at the median-by-count of the
  // longest axis of their bounding box, recursively, into chunk_count boxes of equal counts.
  void assign_chunks(std::size_t ne) {
    std::vector<double> mid(3 * ne);
    for (std::size_t e = 0; e < ne; ++e)
      for (int k = 0; k < 3; ++k)
        mid[3 * e + k] = 0.5 * (mesh.centroids[3 * std::size_t{mesh.edge_faces[2 * e]} + k] +
                                mesh.centroids[3 * std::size_t{mesh.edge_faces[2 * e + 1]} + k]);
    chunk_count = std::min(opt.spatial_chunks, ne);
    std::vector<std::uint32_t> order(ne);
    for (std::size_t e = 0; e < ne; ++e) order[e] = static_cast<std::uint32_t>(e);
    edge_chunk.assign(ne, 0);
    std::uint32_t next_chunk = 0;
    // Edges order[begin, end) into `chunks` chunks: the first chunks / 2 of them get
    // ⌊n·(chunks / 2) / chunks⌋ edges, so every chunk ends with ⌊E / C⌋ or ⌈E / C⌉ edges.
    std::function<void(std::size_t, std::size_t, std::size_t)> split = [&](std::size_t begin, std::size_t end,
                                                                         std::size_t chunks) {
      if (chunks == 1) {
        for (std::size_t i = begin; i < end; ++i) edge_chunk[order[i]] = next_chunk;
        ++next_chunk;
        return;
      }
      double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (std::size_t i = begin; i < end; ++i)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], mid[3 * order[i] + k]), hi[k] = std::max(hi[k], mid[3 * order[i] + k]);
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
      const std::size_t left = chunks / 2, cut = begin + (end - begin) * left / chunks;
      // Ties by edge index, so the split does not depend on the library's nth_element.
      std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(cut),
                       order.begin() + static_cast<std::ptrdiff_t>(end), [&](std::uint32_t x, std::uint32_t y) {
                         const double mx = mid[3 * std::size_t{x} + axis], my = mid[3 * std::size_t{y} + axis];
                         return mx < my || (mx == my && x < y);
                       });
      split(begin, cut, left);
      split(cut, end, chunks - left);
    };
    split(0, ne, chunk_count);
  }

  double reported = 0;  // the largest fraction reported: progress never goes back
  void report(double f) {
    if (!opt.progress || !(f > reported)) return;
    reported = std::min(f, 1.0);
    opt.progress(reported);
  }

  void make_samples() {
    const std::size_t S = std::max<std::size_t>(1, opt.sample_views);
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (std::size_t i = 0; i < S; ++i) {
      const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(S);
      const double r = std::sqrt(std::fmax(0.0, 1.0 - z * z)), phi = golden * static_cast<double>(i);
      for (double c : {r * std::cos(phi), r * std::sin(phi), z}) sample_eyes.push_back(static_cast<float>(3.0 * mesh.radius * c));
    }
  }

  // The fraction of sample eyes in neither of the cluster's exact cones (1 without cones).
  double sampled_probability(const std::vector<std::uint32_t>& f) const {
    const AnchoredCones c = compute_anchored_cones(mesh.planes.data(), mesh.centroids.data(), f.data(), f.size());
    if (!c.valid) return 1.0;
    float fa[3], ba[3], ax[3];
    const double inv = 1.0 / std::cos(c.theta_stored);
    for (int k = 0; k < 3; ++k)
      fa[k] = static_cast<float>(c.front_apex[k]), ba[k] = static_cast<float>(c.back_apex[k]),
      ax[k] = static_cast<float>(c.axis[k] * inv);
    const std::size_t S = sample_eyes.size() / 3;
    std::size_t open = 0;
    for (std::size_t i = 0; i < S; ++i) {
      const float* e = &sample_eyes[3 * i];
      open += !in_anchored_cone(fa, ax, e, 1.0f) && !in_anchored_cone(ba, ax, e, -1.0f);
    }
    return static_cast<double>(open) / static_cast<double>(S);
  }

  static std::vector<std::uint32_t> united(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    std::vector<std::uint32_t> u;
    u.reserve(a.size() + b.size());
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
    return u;
  }

  Builder(const SilhouetteMesh& m, const ForestBuildOptions& o) : mesh(m), opt(o) {
    parallel = chunked_options(o.threads, o.cancel, 4096);
  }

  std::uint32_t find(std::uint32_t x) {
    while (fwd[x] != x) {
      fwd[x] = fwd[fwd[x]];
      x = fwd[x];
    }
    return x;
  }

  // The two unit normals of edge e's faces (as doubles); false when a face is degenerate.
  bool edge_normals(std::size_t e, double n[2][3]) const {
    bool zero = false;
    for (int s = 0; s < 2; ++s) {
      const float* pl = &mesh.planes[4 * mesh.edge_faces[2 * e + s]];
      double len = 0;
      for (int k = 0; k < 3; ++k) n[s][k] = pl[k], len += n[s][k] * n[s][k];
      len = std::sqrt(len);
      zero |= !(len > 0);
      for (int k = 0; k < 3; ++k) n[s][k] = len > 0 ? n[s][k] / len : 0;
    }
    return !zero;
  }

  // A leaf's support set: its edge's two face normals. (Only read for a leaf with a cone, whose
  // faces are not degenerate.)
  void leaf_support(std::uint32_t e, Support* out) const {
    out->n = 2;
    std::memcpy(out->v, &leaf_normals[6 * std::size_t{e}], 6 * sizeof(float));
  }

  const Support& support_of(std::uint32_t n, Support* scratch) const {
    if (node[n].slot != kNone) return slots[node[n].slot].support;
    leaf_support(n, scratch);
    return *scratch;
  }

  NormalCone cone_of(std::uint32_t n) const {
    NormalCone c;
    for (int k = 0; k < 3; ++k) c.u[k] = axis[3 * std::size_t{n} + k];
    c.alpha = node[n].alpha;
    return c;
  }

  // Leaf e's neighbours in the candidate graph: the other edges at its two vertices (of its chunk).
  template <class F>
  void for_leaf_neighbours(std::uint32_t e, F&& f) const {
    for (int s = 0; s < 2; ++s) {
      const std::uint32_t v = mesh.edge_vertices[2 * std::size_t{e} + s];
      for (std::uint32_t i = vstart[v]; i < vstart[v + 1]; ++i) {
        const std::uint32_t x = vedges[i];
        if (x != e && (!chunked || edge_chunk[x] == edge_chunk[e])) f(x);
      }
    }
  }

  std::uint32_t take_slot(std::uint32_t n) {
    std::uint32_t s;
    if (!free_slots.empty()) {
      s = free_slots.back();
      free_slots.pop_back();
    } else {
      s = static_cast<std::uint32_t>(slots.size());
      slots.emplace_back();
    }
    node[n].slot = s;
    return s;
  }

  void release_slot(std::uint32_t n) {
    if (node[n].slot == kNone) return;
    Slot& s = slots[node[n].slot];
    std::vector<std::uint32_t>().swap(s.nbrs);
    queued -= s.queue.size();
    std::vector<QueuedJoin>().swap(s.queue);
    free_slots.push_back(node[n].slot);
    node[n].slot = kNone;
  }

  std::uint32_t add_node() {
    const std::uint32_t id = static_cast<std::uint32_t>(node.size());
    for (int k = 0; k < 3; ++k) axis.push_back(k == 2 ? 1.0 : 0.0);
    node.push_back({M_PI, 1.0, 0, 0, kNone, 0});
    fwd.push_back(id);
    edge_head.push_back(kNone);
    edge_tail.push_back(kNone);
    child_head.push_back(kNone);
    child_tail.push_back(kNone);
    next_sibling.push_back(kNone);
    merged.push_back(0);
    if (chunked) node_chunk.push_back(0);
    return id;
  }

  double load(std::uint32_t n) const {  // k_e·|edges| + k_a·|children|: what P multiplies
    return opt.k_e * static_cast<double>(node[n].edge_count) + opt.k_a * static_cast<double>(node[n].child_count);
  }

  // The normal cone of the join of roots a, b by the build's estimate; with out, the joined
  // support set (left empty when the cone is none or the estimate is MergedCones).
  NormalCone joined(std::uint32_t a, std::uint32_t b, Support* out) const {
    if (node[a].alpha >= M_PI / 2 || node[b].alpha >= M_PI / 2) return NormalCone{};
    if (opt.estimate == ConeEstimate::MergedCones) return merge_cones(cone_of(a), cone_of(b));
    Support sa, sb;
    return join_supports(support_of(a, &sa), support_of(b, &sb), out);
  }

  // The best join of roots with not-culled probabilities pa, pb and pm once joined, and its
  // change of the expected cost (forest_builder.h's sum).
  Evaluated best_join(std::uint32_t a, std::uint32_t b, double pa, double pb, double pm) const {
    const double ka = opt.k_a;
    Evaluated c{2 * ka * pm - ka, Join::Parent};
    const double adopt_ab = (pm - pb) * load(b) + ka * (pm - 1);  // a becomes b's child
    const double adopt_ba = (pm - pa) * load(a) + ka * (pm - 1);
    const double merge = -ka + (pm - pa) * load(a) + (pm - pb) * load(b);
    if (adopt_ab < c.delta) c.delta = adopt_ab, c.op = Join::AdoptAintoB;
    if (adopt_ba < c.delta) c.delta = adopt_ba, c.op = Join::AdoptBintoA;
    if (merge < c.delta) c.delta = merge, c.op = Join::Merge;
    return c;
  }

  Evaluated evaluate(std::uint32_t a, std::uint32_t b) const {
    return best_join(a, b, node[a].prob, node[b].prob, not_culled(joined(a, b, nullptr)));
  }

  bool worth_pushing(double delta) const { return delta < -1e-12 * opt.k_a; }

  static CandidateJoin pack(std::uint32_t a, std::uint32_t b, const Evaluated& e, std::uint32_t stamp_or_record,
                            bool exact_flag) {
    CandidateJoin c;
    c.set_delta(e.delta);
    c.a = a;
    c.b = b;
    c.tag = (stamp_or_record << kTagShift) | (exact_flag ? 4u : 0u) | static_cast<std::uint32_t>(e.op);
    return c;
  }

  // A sampled candidate is stale once either root changed after it was made.
  bool exact_stale(const CandidateJoin& c) const {
    const std::uint32_t t = exact[c.tag >> kTagShift].stamp;
    return node[c.a].stamp > t || node[c.b].stamp > t;
  }

  // Queues root a's best candidate in the build's heap (if it has one).
  void push_head(std::uint32_t a) {
    std::size_t n;
    const QueuedJoin* q;
    if (node[a].stamp == 0) {
      n = leaf_len[a];
      q = leaf_queue.data() + leaf_off[a];  // may be the end when the leaf has no candidate
    } else {
      const std::vector<QueuedJoin>& v = slots[node[a].slot].queue;
      n = v.size();
      q = v.data();
    }
    if (n == 0) return;
    CandidateJoin c;
    std::memcpy(c.delta_bits, q[0].delta_bits, sizeof c.delta_bits);
    c.a = a;
    c.b = q[0].partner_op >> 2;
    c.tag = (node[a].stamp << kTagShift) | (q[0].partner_op & 3u);
    heap.push(c);
  }

  // Removes root a's best candidate from its heap and queues the next best.
  void advance(std::uint32_t a) {
    if (node[a].stamp == 0) {
      std::size_t n = leaf_len[a];
      heap4_pop(leaf_queue.data() + leaf_off[a], n, queued_before);
      leaf_len[a] = static_cast<std::uint32_t>(n);
    } else {
      std::vector<QueuedJoin>& q = slots[node[a].slot].queue;
      std::size_t n = q.size();
      heap4_pop(q.data(), n, queued_before);
      q.pop_back();
      if (q.empty()) std::vector<QueuedJoin>().swap(q);
    }
    --queued;
    push_head(a);
  }

  // Drops a leaf's first candidates (it changed or stopped being a root).
  void drop_leaf_queue(std::uint32_t a) {
    if (node[a].stamp != 0) return;
    queued -= leaf_len[a];
    leaf_len[a] = 0;
  }

  // Makes the heap's top a valid candidate: entries of roots whose heaps were replaced or
  // dropped are discarded, stale candidates taken out of their roots' heaps. False: none left.
  bool settle() {
    while (!heap.empty()) {
      const CandidateJoin g = heap.top();
      if (tag_exact(g.tag)) {
        if (!exact_stale(g)) return true;
        heap.pop();
        ++st.stale_pops;
        continue;
      }
      const std::uint32_t t = g.tag >> kTagShift;
      if (opt.one_heap) {  // every candidate its own entry
        if (node[g.a].stamp <= t && node[g.b].stamp <= t) return true;
        heap.pop();
        ++st.stale_pops;
        continue;
      }
      if (node[g.a].stamp != t) {  // g.a changed or retired: its heap is gone
        heap.pop();
        continue;
      }
      if (node[g.b].stamp <= t) return true;
      heap.pop();
      ++st.stale_pops;
      advance(g.a);
    }
    return false;
  }

  // Takes the (settled) top candidate.
  CandidateJoin take() {
    const CandidateJoin g = heap.top();
    heap.pop();
    if (!tag_exact(g.tag) && !opt.one_heap) advance(g.a);
    return g;
  }

  // Resolves r's neighbour list to current roots (sorted, unique, without r) and makes its heap of
  // candidates (r, x); a long list is evaluated on all cores (the same candidates on any count).
  std::vector<Evaluated> scratch_eval;
  void refresh(std::uint32_t r) {
    Slot& s = slots[node[r].slot];
    std::vector<std::uint32_t>& l = s.nbrs;
    for (std::uint32_t& x : l) x = find(x);
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    l.erase(std::remove(l.begin(), l.end(), r), l.end());
    scratch_eval.resize(l.size());
    constexpr std::size_t kParallelList = 512;
    if (l.size() >= kParallelList && parallel_workers(l.size(), parallel_list_options()) > 1)
      parallel_for(l.size(), parallel_list_options(), [&](std::size_t i) { scratch_eval[i] = evaluate(r, l[i]); });
    else
      for (std::size_t i = 0; i < l.size(); ++i) scratch_eval[i] = evaluate(r, l[i]);
    if (opt.one_heap) {
      for (std::size_t i = 0; i < l.size(); ++i)
        if (worth_pushing(scratch_eval[i].delta)) {
          CandidateJoin c = pack(r, l[i], scratch_eval[i], joins, false);
          heap.push(c);
          ++st.heap_pushes;
        }
      st.heap_peak = std::max(st.heap_peak, heap.size());
      return;
    }
    queued -= s.queue.size();
    s.queue.clear();
    for (std::size_t i = 0; i < l.size(); ++i)
      if (worth_pushing(scratch_eval[i].delta)) s.queue.push_back(queued_join(l[i], scratch_eval[i]));
    heap4_make(s.queue.data(), s.queue.size(), queued_before);
    st.heap_pushes += s.queue.size();
    queued += s.queue.size();
    st.queued_peak = std::max(st.queued_peak, queued);
    push_head(r);
  }
  ParallelOptions parallel_list_options() const {
    ParallelOptions p = parallel;
    p.chunk = 64;
    p.min_per_worker = 256;
    p.cancel = nullptr;  // polled by the join loop
    return p;
  }

  static QueuedJoin queued_join(std::uint32_t partner, const Evaluated& e) {
    QueuedJoin q;
    write_delta(q.delta_bits, e.delta);
    q.partner_op = (partner << 2) | static_cast<std::uint32_t>(e.op);
    return q;
  }

  // into takes over from's neighbour list (from's slot, if any, is released).
  void absorb_neighbours(std::uint32_t into, std::uint32_t from) {
    std::vector<std::uint32_t>& l = slots[node[into].slot].nbrs;
    if (node[from].slot != kNone) {
      const std::vector<std::uint32_t>& f = slots[node[from].slot].nbrs;
      l.insert(l.end(), f.begin(), f.end());
      release_slot(from);
    } else {
      for_leaf_neighbours(from, [&](std::uint32_t x) { l.push_back(x); });
    }
  }

  // r is the result of a join: give it a slot, its leaf's neighbour list if it was a leaf.
  void ensure_slot(std::uint32_t r) {
    if (node[r].slot != kNone) return;
    const std::uint32_t s = take_slot(r);
    for_leaf_neighbours(r, [&](std::uint32_t x) { slots[s].nbrs.push_back(x); });
  }

  // Moves list `from` (head, tail per list; next per element) onto the end of list `into`: own
  // edges and children are both such lists.
  static void splice_list(std::vector<std::uint32_t>& head, std::vector<std::uint32_t>& tail,
                          std::vector<std::uint32_t>& next, std::uint32_t into, std::uint32_t from) {
    if (head[into] == kNone)
      head[into] = head[from];
    else
      next[tail[into]] = head[from];
    tail[into] = tail[from];
    head[from] = tail[from] = kNone;
  }

  void append_edges(std::uint32_t into, std::uint32_t from) {
    if (edge_head[from] == kNone) return;
    splice_list(edge_head, edge_tail, next_edge, into, from);
    node[into].edge_count += node[from].edge_count;
    node[from].edge_count = 0;
  }

  void append_child(std::uint32_t into, std::uint32_t child) {
    if (child_head[into] == kNone)
      child_head[into] = child;
    else
      next_sibling[child_tail[into]] = child;
    child_tail[into] = child;
    ++node[into].child_count;
  }

  void append_children(std::uint32_t into, std::uint32_t from) {
    if (child_head[from] == kNone) return;
    splice_list(child_head, child_tail, next_sibling, into, from);
    node[into].child_count += node[from].child_count;
    node[from].child_count = 0;
  }

  // The leaves, in parallel: each edge's normal cone (its two faces') and, sampled, its P.
  void make_leaves(std::size_t ne, bool sampled) {
    for (std::size_t e = 0; e < ne; ++e) add_node();
    next_edge.assign(ne, kNone);
    leaf_normals.resize(6 * ne);
    for (std::size_t e = 0; e < ne; ++e) {
      edge_head[e] = edge_tail[e] = static_cast<std::uint32_t>(e);
      node[e].edge_count = 1;
      if (chunked) node_chunk[e] = edge_chunk[e];
    }
    constexpr std::size_t kBlock = 1 << 16;
    for (std::size_t b0 = 0; b0 < ne; b0 += kBlock) {
      throw_if_cancelled(opt.cancel);
      report(0.05 * static_cast<double>(b0) / static_cast<double>(ne));
      parallel_for(std::min(kBlock, ne - b0), parallel, [&](std::size_t i) {
        const std::size_t e = b0 + i;
        double n[2][3];
        NormalCone c;
        const bool normals = edge_normals(e, n);
        for (int t = 0; t < 2; ++t)
          for (int k = 0; k < 3; ++k) leaf_normals[6 * e + 3 * t + k] = normals ? static_cast<float>(n[t][k]) : 0.0f;
        if (normals) {
          NormalCone a, b;
          for (int k = 0; k < 3; ++k) a.u[k] = n[0][k], b.u[k] = n[1][k];
          a.alpha = b.alpha = 0;
          c = merge_cones(a, b);
          if (c.alpha == 0) c = a;
        }
        for (int k = 0; k < 3; ++k) axis[3 * e + k] = c.u[k];
        node[e].alpha = c.alpha;
        node[e].prob = not_culled(c);
        if (sampled) {
          const std::uint32_t f0 = mesh.edge_faces[2 * e], f1 = mesh.edge_faces[2 * e + 1];
          faces[e] = {std::min(f0, f1), std::max(f0, f1)};
          prob_sampled[e] = sampled_probability(faces[e]);
        }
      });
    }
    for (std::size_t e = 0; e < ne; ++e) st.predicted_cost_leaves += opt.k_a + node[e].prob * opt.k_e;
    st.leaves = ne;
  }

  // The candidate graph (edges that share a vertex) and its joins, evaluated in parallel and
  // heapified at once.
  void make_candidates(std::size_t ne) {
    vstart.assign(mesh.vertex_count + 1, 0);
    vedges.resize(2 * ne);
    for (std::size_t i = 0; i < 2 * ne; ++i) ++vstart[mesh.edge_vertices[i] + 1];
    for (std::size_t v = 0; v < mesh.vertex_count; ++v) vstart[v + 1] += vstart[v];
    {
      std::vector<std::uint32_t> fill(vstart.begin(), vstart.end() - 1);
      for (std::size_t i = 0; i < 2 * ne; ++i) vedges[fill[mesh.edge_vertices[i]]++] = static_cast<std::uint32_t>(i / 2);
    }
    // Per edge e its neighbours x > e, sorted and unique: counted, then evaluated in place.
    auto neighbours_above = [&](std::uint32_t e, std::vector<std::uint32_t>& out) {
      out.clear();
      for_leaf_neighbours(e, [&](std::uint32_t x) {
        if (x > e) out.push_back(x);
      });
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    };
    const unsigned workers = parallel_workers(ne, parallel);
    std::vector<std::vector<std::uint32_t>> scratch(workers);
    std::vector<std::size_t> offset(ne + 1, 0);
    parallel_for_workers(ne, parallel, [&](std::size_t e, unsigned w) {
      neighbours_above(static_cast<std::uint32_t>(e), scratch[w]);
      offset[e + 1] = scratch[w].size();
    });
    for (std::size_t e = 0; e < ne; ++e) offset[e + 1] += offset[e];
    leaf_queue.resize(offset[ne]);
    leaf_len.assign(ne, 0);
    constexpr std::size_t kBlock = 1 << 15;
    for (std::size_t b0 = 0; b0 < ne; b0 += kBlock) {
      throw_if_cancelled(opt.cancel);
      report(0.05 + 0.10 * static_cast<double>(b0) / static_cast<double>(ne));
      parallel_for_workers(std::min(kBlock, ne - b0), parallel, [&](std::size_t i, unsigned w) {
        const std::uint32_t e = static_cast<std::uint32_t>(b0 + i);
        neighbours_above(e, scratch[w]);
        QueuedJoin* q = leaf_queue.data() + offset[e];  // offset[e] may be the end (no candidates)
        std::size_t n = 0;
        for (std::uint32_t x : scratch[w]) {
          const Evaluated v = evaluate(e, x);
          if (worth_pushing(v.delta)) q[n++] = queued_join(x, v);
        }
        heap4_make(q, n, queued_before);
        leaf_len[e] = static_cast<std::uint32_t>(n);
      });
    }
    leaf_off = std::move(offset);
    std::vector<CandidateJoin> heads;
    if (opt.one_heap) {  // every first candidate its own entry
      for (std::size_t e = 0; e < ne; ++e)
        for (std::uint32_t i = 0; i < leaf_len[e]; ++i) {
          const QueuedJoin& q = leaf_queue[leaf_off[e] + i];
          CandidateJoin c;
          std::memcpy(c.delta_bits, q.delta_bits, sizeof c.delta_bits);
          c.a = static_cast<std::uint32_t>(e);
          c.b = q.partner_op >> 2;
          c.tag = q.partner_op & 3u;
          heads.push_back(c);
        }
      st.heap_pushes += heads.size();
      std::vector<QueuedJoin>().swap(leaf_queue);
      leaf_len.assign(ne, 0);
      heap.assign(std::move(heads));
      return;
    }
    heads.reserve(ne);
    for (std::size_t e = 0; e < ne; ++e) {
      queued += leaf_len[e];
      if (leaf_len[e] == 0) continue;
      const QueuedJoin& q = leaf_queue[leaf_off[e]];
      CandidateJoin c;
      std::memcpy(c.delta_bits, q.delta_bits, sizeof c.delta_bits);
      c.a = static_cast<std::uint32_t>(e);
      c.b = q.partner_op >> 2;
      c.tag = q.partner_op & 3u;  // stamp 0
      heads.push_back(c);
    }
    st.heap_pushes += queued;
    st.queued_peak = queued;
    heap.assign(std::move(heads));
  }

  void run(SilhouetteForest& forest) {
    const std::size_t ne = mesh.edge_count();
    if (2 * std::uint64_t{ne} > kMaxStamp)
      throw InputError("the forest build takes at most " + std::to_string(kMaxStamp / 2) + " edges; this mesh has " +
                       std::to_string(ne) + " (build a coarser level)");
    const bool sampled = opt.probability == ProbabilityModel::SampledViews;
    if (sampled) {
      make_samples();
      faces.resize(ne);
      prob_sampled.assign(ne, 1.0);
    }
    chunked = opt.spatial_chunks > 1 && ne > 0;
    if (chunked) assign_chunks(ne);
    // Room for the leaves and a parent per two of them (a larger build grows).
    const std::size_t room = ne + ne / 2;
    for (auto* v : {&fwd, &edge_head, &edge_tail, &child_head, &child_tail,
                    &next_sibling})
      v->reserve(room);
    axis.reserve(3 * room);
    node.reserve(room);
    merged.reserve(room);
    make_leaves(ne, sampled);
    make_candidates(ne);
    for (std::size_t step = 0;; ++step) {
      if (step % 256 == 0) {
        throw_if_cancelled(opt.cancel);
        report(0.15 + 0.85 * static_cast<double>(step) / static_cast<double>(step + queued));
      }
      st.heap_peak = std::max(st.heap_peak, heap.size());
      if (!settle()) break;
      const CandidateJoin c = take();
      Support ms;
      const NormalCone m = joined(c.a, c.b, &ms);
      std::vector<std::uint32_t> joined_faces;
      double p_sampled = 1;
      Join op = tag_op(c.tag);
      if (sampled) {
        // Lazy evaluation with the exact cones of the joined cluster.
        joined_faces = united(faces[c.a], faces[c.b]);
        if (!tag_exact(c.tag)) {
          const double pm = sampled_probability(joined_faces);
          const Evaluated x = best_join(c.a, c.b, prob_sampled[c.a], prob_sampled[c.b], pm);
          ++st.exact_evaluations;
          if (!worth_pushing(x.delta)) continue;
          if (exact.size() > kMaxStamp) throw InputError("the sampled forest build ran out of candidate records");
          const CandidateJoin xc = pack(c.a, c.b, x, static_cast<std::uint32_t>(exact.size()), true);
          exact.push_back({joins, pm});
          if (settle() && join_before(heap.top(), xc)) {
            heap.push(xc);
            continue;
          }
          op = x.op;
          p_sampled = pm;
        } else {
          p_sampled = exact[c.tag >> kTagShift].p_joined;
        }
      }
      ++joins;
      std::uint32_t r = 0;
      switch (op) {
        case Join::Parent: {
          r = add_node();
          take_slot(r);
          append_child(r, c.a);
          append_child(r, c.b);
          next_sibling[c.b] = kNone;
          if (chunked) node_chunk[r] = node_chunk[c.a];
          drop_leaf_queue(c.a);
          drop_leaf_queue(c.b);
          node[c.a].stamp = node[c.b].stamp = kRetired;
          fwd[c.a] = fwd[c.b] = r;
          absorb_neighbours(r, c.a);
          absorb_neighbours(r, c.b);
          ++st.parents;
          break;
        }
        case Join::AdoptAintoB:
        case Join::AdoptBintoA: {
          const std::uint32_t child = op == Join::AdoptAintoB ? c.a : c.b;
          r = op == Join::AdoptAintoB ? c.b : c.a;
          ensure_slot(r);
          append_child(r, child);
          next_sibling[child] = kNone;
          drop_leaf_queue(r);
          drop_leaf_queue(child);
          node[child].stamp = kRetired;
          fwd[child] = r;
          absorb_neighbours(r, child);
          ++st.adoptions;
          break;
        }
        case Join::Merge: {
          r = c.a;
          ensure_slot(r);
          append_edges(r, c.b);
          append_children(r, c.b);
          drop_leaf_queue(r);
          drop_leaf_queue(c.b);
          node[c.b].stamp = kRetired;  // dead: its edges and children now belong to r
          merged[c.b] = 1;
          fwd[c.b] = r;
          absorb_neighbours(r, c.b);
          ++st.merges;
          break;
        }
      }
      for (int k = 0; k < 3; ++k) axis[3 * std::size_t{r} + k] = m.u[k];
      node[r].alpha = m.alpha;
      node[r].prob = not_culled(m);
      slots[node[r].slot].support = ms;
      if (sampled) {
        if (r >= faces.size()) faces.resize(r + 1), prob_sampled.resize(r + 1, 1.0);
        faces[r] = std::move(joined_faces);
        prob_sampled[r] = p_sampled;
        for (std::uint32_t x : {c.a, c.b})
          if (x != r) std::vector<std::uint32_t>().swap(faces[x]);
      }
      node[r].stamp = joins;
      refresh(r);
    }
    finish(forest);
  }

  // The result, without the nodes merged away (ids renumbered in order, so the roots' and the
  // children's order is kept), and its expected cost by the same model.
  void finish(SilhouetteForest& forest) {
    // The build's working state goes first, so the result does not add to its peak.
    heap.release();
    std::vector<Slot>().swap(slots);
    std::vector<std::uint32_t>().swap(free_slots);
    std::vector<std::uint32_t>().swap(vstart);
    std::vector<std::uint32_t>().swap(vedges);
    std::vector<QueuedJoin>().swap(leaf_queue);
    std::vector<float>().swap(leaf_normals);
    std::vector<std::size_t>().swap(leaf_off);
    std::vector<std::uint32_t>().swap(leaf_len);
    std::vector<std::vector<std::uint32_t>>().swap(faces);
    const std::size_t nn = node.size();
    std::vector<std::uint32_t> id(nn, kNone);
    std::uint32_t kept = 0;
    for (std::size_t n = 0; n < nn; ++n)
      if (!merged[n]) id[n] = kept++;
    std::vector<std::uint8_t>().swap(merged);
    // One array at a time, each freed once copied: the axes, the roots and P, the own edges, the
    // children.
    forest.node_axis.resize(3 * std::size_t{kept});
    for (std::size_t n = 0; n < nn; ++n)
      if (id[n] != kNone)
        for (int k = 0; k < 3; ++k) forest.node_axis[3 * std::size_t{id[n]} + k] = axis[3 * n + k];
    std::vector<double>().swap(axis);
    std::vector<double> kept_prob(kept);
    for (std::size_t n = 0; n < nn; ++n) {
      if (id[n] == kNone) continue;
      kept_prob[id[n]] = node[n].prob;
      if (node[n].stamp != kRetired) forest.roots.push_back(id[n]);
    }
    forest.node_edges.resize(kept);
    for (std::size_t n = 0; n < nn; ++n) {
      if (id[n] == kNone) continue;
      auto& e = forest.node_edges[id[n]];
      e.reserve(node[n].edge_count);
      for (std::uint32_t x = edge_head[n]; x != kNone; x = next_edge[x]) e.push_back(x);
    }
    for (auto* v : {&edge_head, &edge_tail, &next_edge}) std::vector<std::uint32_t>().swap(*v);
    forest.node_children.resize(kept);
    for (std::size_t n = 0; n < nn; ++n) {
      if (id[n] == kNone) continue;
      auto& ch = forest.node_children[id[n]];
      ch.reserve(node[n].child_count);
      for (std::uint32_t x = child_head[n]; x != kNone; x = next_sibling[x]) ch.push_back(id[x]);
    }
    for (auto* v : {&child_head, &child_tail, &next_sibling, &fwd}) std::vector<std::uint32_t>().swap(*v);
    std::vector<NodeState>().swap(node);
    if (chunked) {
      // Chunk by chunk (each chunk's roots in the order of their ids, as without chunks).
      std::vector<std::uint32_t> kept_chunk(kept);
      for (std::size_t n = 0; n < nn; ++n)
        if (id[n] != kNone) kept_chunk[id[n]] = node_chunk[n];
      std::stable_sort(forest.roots.begin(), forest.roots.end(),
                       [&](std::uint32_t x, std::uint32_t y) { return kept_chunk[x] < kept_chunk[y]; });
      forest.chunk_roots.assign(chunk_count + 1, 0);
      for (std::uint32_t r : forest.roots) ++forest.chunk_roots[kept_chunk[r] + 1];
      for (std::size_t c = 0; c < chunk_count; ++c) forest.chunk_roots[c + 1] += forest.chunk_roots[c];
    }
    std::vector<double> parent_prob(kept, 1.0);
    std::vector<std::uint32_t> stack(forest.roots.begin(), forest.roots.end());
    while (!stack.empty()) {
      const std::uint32_t n = stack.back();
      stack.pop_back();
      st.predicted_cost += parent_prob[n] * opt.k_a + kept_prob[n] * opt.k_e * static_cast<double>(forest.node_edges[n].size());
      for (std::uint32_t ch : forest.node_children[n]) {
        parent_prob[ch] = kept_prob[n];
        stack.push_back(ch);
      }
    }
  }
};

}  // namespace

SilhouetteForest build_silhouette_forest(const SilhouetteMesh& mesh, const ForestBuildOptions& options,
                                         ForestBuildStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  SilhouetteForest forest;
  {
    Builder b(mesh, options);
    b.run(forest);
    b.report(1.0);
    b.st.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = b.st;
  }
  return forest;
}

}  // namespace silclip
