// silclip — building the search forest of anchored cones bottom-up (Sander et al. 2000, §5.2).
//
// Every edge starts as its own node (a leaf with one edge). Two roots a, b that are linked in
// the candidate graph (some edge of a shares a vertex with some edge of b) can be joined:
//   parent(a, b)  a new root with no edges and children a, b;
//   adopt(a, b)   a becomes a child of b (and adopt(b, a) the other way);
//   merge(a, b)   one node with the edges of both and the children of both.
// A heap orders the possible joins by the predicted decrease in the expected extraction cost;
// joins are made while one decreases it. Equal decreases are taken in the order of the two
// roots' ids (join_heap.h), so the forest does not depend on the order candidates were queued
// in or on the thread count. Cost of a node visited by the traversal:
//   cost(node) = k_a + P(node | parent not culled) · (k_e·|edges| + Σ cost(children)),
// k_a the cost of the cone test, k_e of an edge test, P the probability that a random eye is in
// neither of the node's cones (far field: P = sin α, α the half-angle of a bound of the node's
// normal cone). The expected cost is then a plain sum over the nodes and every join's change of
// it is closed-form: docs/correctness.md, "The forest's expected cost". k_a / k_e = 16 by
// default, measured on this run time (the paper's 4/3 is --edge-cost 3; docs/benchmarks.md,
// "The cost ratio k_a/k_e").
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/cancellation.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// Node ids in the order the nodes were made (the leaves by their edges, then the parents the
// joins made); a node merged into another is not kept, so every node is a root or the child of
// exactly one node.
// What a build of this code gives, as far as the preprocessing cache knows it (io/cached_preprocessing.h
// keys every entry with it): raise it with any change to the forest a build gives, its
// flattening or its frustum bounds. 2: joins of equal cost taken in the order of the roots' ids.
constexpr std::uint32_t kForestBuildVersion = 2;

struct SilhouetteForest {
  std::vector<std::vector<std::uint32_t>> node_edges;     // per node: its own edges
  std::vector<std::vector<std::uint32_t>> node_children;  // per node: its children
  std::vector<double> node_axis;                          // 3 per node: the build's normal-cone axis (hint)
  std::vector<std::uint32_t> roots;
  // With spatial chunks (ForestBuildOptions::spatial_chunks > 1): chunk c's roots are
  // roots[chunk_roots[c] .. chunk_roots[c + 1]), chunks in the split's order; C + 1 entries. Empty
  // without chunks.
  std::vector<std::uint32_t> chunk_roots;
};

// How the build bounds a candidate join's normal cone (its α, hence P):
//   SupportSet   per node the kMaxSupport normals farthest from its axis; a join's cone is
//                Gilbert's axis over the union of both sets and the largest angle to them (what
//                the exact cones do, over a subset: close to exact, slightly optimistic);
//   MergedCones  the smallest cone containing both children's cones (O(1), an upper bound
//                that loosens with depth).
enum class ConeEstimate { SupportSet, MergedCones };

// How P is computed:
//   FarField      P = sin α of the estimated normal cone, for every candidate (above);
//   SampledViews  quadrature over the views the statistics use: for the join at the top of the
//                 heap, the exact anchored cones of the joined cluster (anchored_cones.h) are
//                 computed and P = the fraction of `sample_views` eyes on the 3R sphere
//                 (a Fibonacci lattice) that fall in neither cone; the join is re-queued with the
//                 exact change when that is no longer the best (lazy evaluation). The heap is
//                 still ordered by far-field estimates for candidates not yet popped.
enum class ProbabilityModel { FarField, SampledViews };

struct ForestBuildOptions {
  double k_a = 4.0;  // cost of testing a node's cones
  double k_e = 0.25; // cost of testing one edge (k_a / k_e = 16; the paper's 4/3 is 3)
  ConeEstimate estimate = ConeEstimate::SupportSet;
  ProbabilityModel probability = ProbabilityModel::FarField;
  std::size_t sample_views = 128;
  // Spatial chunks under the cones: C > 1 splits the edges' midpoints (the midpoint of the two
  // faces' centroids) at the median of the longest axis of their bounding box, recursively (a
  // k-d split, ties by edge index), into C boxes of ⌊E / C⌋ or ⌈E / C⌉ edges, and builds the
  // forest of each chunk by itself with the greedy above (a join is only considered between
  // roots of one chunk), the roots grouped by chunk in the split's order (chunk_roots). Every
  // node's edges then lie in one box of the model, so its bounding sphere is small and a view
  // frustum culls whole chunks (frustum_culling.h). 0 or 1: one chunk, the forest as without this
  // option, node for node. More chunks than edges: one edge each.
  std::size_t spatial_chunks = 0;
  const CancelFlag* cancel = nullptr;  // set from another thread: the build throws Cancelled
  // Threads for the leaves, the candidate graph's joins and long neighbour lists (0: all cores);
  // the forest is the same for any count (the joins are made in one order: join_heap.h).
  unsigned threads = 0;
  // Every candidate its own entry of one heap instead of per root a heap of its own candidates
  // (join_heap.h): the same forest, with more memory and time; the reference the two-level
  // queue is tested against.
  bool one_heap = false;
  // Called on the build's thread now and then with the fraction done, in [0, 1] and never
  // decreasing: the leaves to 0.05, the candidate graph to 0.15, then the joins by the heap's
  // candidates popped over those pushed so far (an estimate: later pushes add work). Null: not
  // called.
  std::function<void(double)> progress;
};

struct ForestBuildStats {
  std::size_t leaves = 0, parents = 0, adoptions = 0, merges = 0;
  // heap_pushes: candidates queued; stale_pops: those found stale when they came to the top (a
  // root's candidates that leave with its heap when it changes are not popped, so not counted).
  std::size_t heap_pushes = 0, stale_pops = 0;
  std::size_t exact_evaluations = 0;  // SampledViews: joins evaluated with exact cones
  double predicted_cost_leaves = 0;  // expected cost per view of the flat list of edges
  double predicted_cost = 0;         // of the final forest (by the build's cone bounds)
  double build_s = 0;
  std::size_t queued_peak = 0;  // the most candidates queued at once (join_heap.h: every root's heap)
  std::size_t heap_peak = 0;    // the most entries in the heap of the roots' best candidates
};

SilhouetteForest build_silhouette_forest(const SilhouetteMesh& mesh, const ForestBuildOptions& options = {},
                                         ForestBuildStats* stats = nullptr);

}  // namespace silclip
