// silclip — bottom-up forest construction by a heap of joins (see forest_builder.h).
#include "silhouette/forest_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <queue>

#include "geom/gilbert_closest_point.h"
#include "silhouette/anchored_cones.h"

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

struct Candidate {
  double delta;
  std::uint32_t a, b, va, vb;
  Join op;
  bool exact = false;     // delta from the sampled model (SampledViews)
  double p_joined = 1;    // with exact: the joined cluster's sampled P
  bool operator<(const Candidate& o) const { return delta > o.delta; }  // min-heap on delta
};

struct Builder {
  const SilhouetteMesh& mesh;
  ForestBuildOptions opt;
  SilhouetteForest& forest;
  std::vector<NormalCone> cone;
  std::vector<Support> support;
  std::vector<double> prob;
  std::vector<std::uint32_t> version, fwd;
  std::vector<std::uint8_t> is_root;
  std::vector<std::vector<std::uint32_t>> nbrs;
  std::priority_queue<Candidate> heap;
  ForestBuildStats st;
  // SampledViews: per root its sorted faces and sampled P; the sample eyes (local frame).
  std::vector<std::vector<std::uint32_t>> faces;
  std::vector<double> prob_sampled;
  std::vector<float> sample_eyes;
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

  Builder(const SilhouetteMesh& m, const ForestBuildOptions& o, SilhouetteForest& f) : mesh(m), opt(o), forest(f) {}

  std::uint32_t find(std::uint32_t x) {
    while (fwd[x] != x) {
      fwd[x] = fwd[fwd[x]];
      x = fwd[x];
    }
    return x;
  }

  std::uint32_t add_node() {
    const std::uint32_t id = static_cast<std::uint32_t>(cone.size());
    forest.node_edges.emplace_back();
    forest.node_children.emplace_back();
    cone.emplace_back();
    support.emplace_back();
    prob.push_back(1);
    version.push_back(0);
    fwd.push_back(id);
    is_root.push_back(1);
    nbrs.emplace_back();
    if (chunked) node_chunk.push_back(0);
    return id;
  }

  double load(std::uint32_t n) const {  // k_e·|edges| + k_a·|children|: what P multiplies
    return opt.k_e * static_cast<double>(forest.node_edges[n].size()) +
           opt.k_a * static_cast<double>(forest.node_children[n].size());
  }

  // The best join of roots a, b and its change of the expected cost (forest_builder.h's sum).
  NormalCone joined(std::uint32_t a, std::uint32_t b, Support* out) const {
    if (cone[a].alpha >= M_PI / 2 || cone[b].alpha >= M_PI / 2) return NormalCone{};
    if (opt.estimate == ConeEstimate::MergedCones) return merge_cones(cone[a], cone[b]);
    return join_supports(support[a], support[b], out);
  }

  // The best join of roots with not-culled probabilities pa, pb and pm once joined, and its
  // change of the expected cost (forest_builder.h's sum).
  Candidate best_join(std::uint32_t a, std::uint32_t b, double pa, double pb, double pm) const {
    const double ka = opt.k_a;
    Candidate c{2 * ka * pm - ka, a, b, version[a], version[b], Join::Parent};
    const double adopt_ab = (pm - pb) * load(b) + ka * (pm - 1);  // a becomes b's child
    const double adopt_ba = (pm - pa) * load(a) + ka * (pm - 1);
    const double merge = -ka + (pm - pa) * load(a) + (pm - pb) * load(b);
    if (adopt_ab < c.delta) c.delta = adopt_ab, c.op = Join::AdoptAintoB;
    if (adopt_ba < c.delta) c.delta = adopt_ba, c.op = Join::AdoptBintoA;
    if (merge < c.delta) c.delta = merge, c.op = Join::Merge;
    return c;
  }

  Candidate evaluate(std::uint32_t a, std::uint32_t b) const {
    return best_join(a, b, prob[a], prob[b], not_culled(joined(a, b, nullptr)));
  }

  void push(std::uint32_t a, std::uint32_t b) {
    const Candidate c = evaluate(a, b);
    if (c.delta < -1e-12 * opt.k_a) {
      heap.push(c);
      ++st.heap_pushes;
    }
  }

  // Resolves r's neighbour list to current roots (sorted, unique, without r) and queues every pair.
  void refresh(std::uint32_t r) {
    std::vector<std::uint32_t>& l = nbrs[r];
    for (std::uint32_t& x : l) x = find(x);
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    l.erase(std::remove(l.begin(), l.end(), r), l.end());
    for (std::uint32_t x : l) push(r, x);
  }

  void absorb_neighbours(std::uint32_t into, std::uint32_t from) {
    nbrs[into].insert(nbrs[into].end(), nbrs[from].begin(), nbrs[from].end());
    std::vector<std::uint32_t>().swap(nbrs[from]);
  }

  void run() {
    const std::size_t ne = mesh.edge_count();
    const bool sampled = opt.probability == ProbabilityModel::SampledViews;
    if (sampled) {
      make_samples();
      faces.resize(ne);
      prob_sampled.assign(ne, 1.0);
    }
    forest.node_edges.reserve(2 * ne);
    forest.node_children.reserve(2 * ne);
    chunked = opt.spatial_chunks > 1 && ne > 0;
    if (chunked) assign_chunks(ne);
    // Leaves: the normal cone of an edge's two faces.
    for (std::size_t e = 0; e < ne; ++e) {
      if (e % 4096 == 0) {
        throw_if_cancelled(opt.cancel);
        report(0.05 * static_cast<double>(e) / static_cast<double>(ne));
      }
      const std::uint32_t id = add_node();
      forest.node_edges[id].push_back(static_cast<std::uint32_t>(e));
      if (chunked) node_chunk[id] = edge_chunk[e];
      double n[2][3];
      bool zero = false;
      for (int s = 0; s < 2; ++s) {
        const float* pl = &mesh.planes[4 * mesh.edge_faces[2 * e + s]];
        double len = 0;
        for (int k = 0; k < 3; ++k) n[s][k] = pl[k], len += n[s][k] * n[s][k];
        len = std::sqrt(len);
        zero |= !(len > 0);
        for (int k = 0; k < 3; ++k) n[s][k] = len > 0 ? n[s][k] / len : 0;
      }
      NormalCone c;
      if (!zero) {
        NormalCone a, b;
        for (int k = 0; k < 3; ++k) a.u[k] = n[0][k], b.u[k] = n[1][k];
        a.alpha = b.alpha = 0;
        c = merge_cones(a, b);
        if (c.alpha == 0) c = a;
      }
      cone[id] = c;
      prob[id] = not_culled(c);
      support[id].n = zero ? 0 : 2;
      for (int t = 0; t < support[id].n; ++t)
        for (int k = 0; k < 3; ++k) support[id].v[t][k] = static_cast<float>(n[t][k]);
      st.predicted_cost_leaves += opt.k_a + prob[id] * opt.k_e;
      if (sampled) {
        const std::uint32_t f0 = mesh.edge_faces[2 * e], f1 = mesh.edge_faces[2 * e + 1];
        faces[id] = {std::min(f0, f1), std::max(f0, f1)};
        prob_sampled[id] = sampled_probability(faces[id]);
      }
    }
    st.leaves = ne;
    // The candidate graph: edges that share a vertex.
    {
      std::vector<std::uint32_t> start(mesh.vertex_count + 1, 0), list(2 * ne);
      for (std::size_t i = 0; i < 2 * ne; ++i) ++start[mesh.edge_vertices[i] + 1];
      for (std::size_t v = 0; v < mesh.vertex_count; ++v) start[v + 1] += start[v];
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < 2 * ne; ++i) list[fill[mesh.edge_vertices[i]]++] = static_cast<std::uint32_t>(i / 2);
      for (std::size_t e = 0; e < ne; ++e) {
        if (e % 4096 == 0) {
          throw_if_cancelled(opt.cancel);
          report(0.05 + 0.10 * static_cast<double>(e) / static_cast<double>(ne));
        }
        for (int s = 0; s < 2; ++s) {
          const std::uint32_t v = mesh.edge_vertices[2 * e + s];
          for (std::uint32_t i = start[v]; i < start[v + 1]; ++i)
            if (list[i] != e && (!chunked || edge_chunk[list[i]] == edge_chunk[e])) nbrs[e].push_back(list[i]);
        }
        std::sort(nbrs[e].begin(), nbrs[e].end());
        nbrs[e].erase(std::unique(nbrs[e].begin(), nbrs[e].end()), nbrs[e].end());
        for (std::uint32_t x : nbrs[e])
          if (x > e) push(static_cast<std::uint32_t>(e), x);
      }
    }
    for (std::size_t step = 0; !heap.empty(); ++step) {
      if (step % 256 == 0) {
        throw_if_cancelled(opt.cancel);
        report(0.15 + 0.85 * static_cast<double>(step) / static_cast<double>(step + heap.size()));
      }
      const Candidate c = heap.top();
      heap.pop();
      if (!is_root[c.a] || !is_root[c.b] || version[c.a] != c.va || version[c.b] != c.vb) {
        ++st.stale_pops;
        continue;
      }
      Support ms;
      const NormalCone m = joined(c.a, c.b, &ms);
      std::vector<std::uint32_t> joined_faces;
      double p_sampled = 1;
      Join op = c.op;
      if (sampled) {
        // Lazy evaluation with the exact cones of the joined cluster.
        joined_faces = united(faces[c.a], faces[c.b]);
        if (!c.exact) {
          const double pm = sampled_probability(joined_faces);
          Candidate x = best_join(c.a, c.b, prob_sampled[c.a], prob_sampled[c.b], pm);
          ++st.exact_evaluations;
          if (!(x.delta < -1e-12 * opt.k_a)) continue;
          x.exact = true;
          x.p_joined = pm;
          if (!heap.empty() && x.delta > heap.top().delta) {
            heap.push(x);
            continue;
          }
          op = x.op;
          p_sampled = x.p_joined;
        } else {
          p_sampled = c.p_joined;
        }
      }
      std::uint32_t r = 0;
      switch (op) {
        case Join::Parent: {
          r = add_node();
          forest.node_children[r] = {c.a, c.b};
          if (chunked) node_chunk[r] = node_chunk[c.a];
          is_root[c.a] = is_root[c.b] = 0;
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
          forest.node_children[r].push_back(child);
          is_root[child] = 0;
          fwd[child] = r;
          absorb_neighbours(r, child);
          ++st.adoptions;
          break;
        }
        case Join::Merge: {
          r = c.a;
          auto& e = forest.node_edges[r];
          auto& eb = forest.node_edges[c.b];
          e.insert(e.end(), eb.begin(), eb.end());
          std::vector<std::uint32_t>().swap(eb);
          auto& ch = forest.node_children[r];
          auto& chb = forest.node_children[c.b];
          ch.insert(ch.end(), chb.begin(), chb.end());
          std::vector<std::uint32_t>().swap(chb);
          is_root[c.b] = 0;  // dead: its edges and children now belong to r
          fwd[c.b] = r;
          absorb_neighbours(r, c.b);
          ++st.merges;
          break;
        }
      }
      cone[r] = m;
      support[r] = ms;
      prob[r] = not_culled(m);
      if (sampled) {
        if (r >= faces.size()) faces.resize(r + 1), prob_sampled.resize(r + 1, 1.0);
        faces[r] = std::move(joined_faces);
        prob_sampled[r] = p_sampled;
        for (std::uint32_t x : {c.a, c.b})
          if (x != r) std::vector<std::uint32_t>().swap(faces[x]);
      }
      ++version[r];
      refresh(r);
    }
    // Roots, and the expected cost of the result by the same model.
    std::vector<double> parent_prob(cone.size(), 1.0);
    for (std::uint32_t n = 0; n < cone.size(); ++n)
      if (is_root[n]) forest.roots.push_back(n);
    if (chunked) {
      // Chunk by chunk (each chunk's roots in the order of their ids, as without chunks).
      std::stable_sort(forest.roots.begin(), forest.roots.end(),
                       [&](std::uint32_t x, std::uint32_t y) { return node_chunk[x] < node_chunk[y]; });
      forest.chunk_roots.assign(chunk_count + 1, 0);
      for (std::uint32_t r : forest.roots) ++forest.chunk_roots[node_chunk[r] + 1];
      for (std::size_t c = 0; c < chunk_count; ++c) forest.chunk_roots[c + 1] += forest.chunk_roots[c];
    }
    std::vector<std::uint32_t> stack(forest.roots.begin(), forest.roots.end());
    while (!stack.empty()) {
      const std::uint32_t n = stack.back();
      stack.pop_back();
      st.predicted_cost += parent_prob[n] * opt.k_a + prob[n] * opt.k_e * static_cast<double>(forest.node_edges[n].size());
      for (std::uint32_t ch : forest.node_children[n]) {
        parent_prob[ch] = prob[n];
        stack.push_back(ch);
      }
    }
    forest.node_axis.resize(3 * cone.size());
    for (std::size_t n = 0; n < cone.size(); ++n)
      for (int k = 0; k < 3; ++k) forest.node_axis[3 * n + k] = cone[n].u[k];
  }
};

}  // namespace

SilhouetteForest build_silhouette_forest(const SilhouetteMesh& mesh, const ForestBuildOptions& options,
                                         ForestBuildStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  SilhouetteForest forest;
  Builder b(mesh, options, forest);
  b.run();
  b.report(1.0);
  b.st.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats) *stats = b.st;
  return forest;
}

}  // namespace silclip
