// silclip — the forest as the run time reads it (Sander et al. 2000, §5): one array in
// depth-first order with skip offsets, no pointer chasing. Each node's record is followed
// directly by its own edges, four to a group (the two face planes of each edge, transposed:
// a structure of arrays, so four edges' planes are evaluated in four SIMD lanes with no
// shuffle), then by its children's subtrees; `skip` is the offset of the record after the
// subtree. The traversal
//     u = 0; while (u < size) { node at u: in a cone? u = skip : (test its groups, u = next) }
// therefore reads memory forward only, sequentially except where a culled subtree is jumped
// over, so the hardware prefetcher (and one software prefetch of the skip target) hides part of
// the latency, which is what a view costs on a large model (docs/benchmarks.md, Table 2).
// A group's unused lanes hold the plane (0, 0, 0, 0): never front-facing on either side, so
// never a silhouette edge, and not counted as tested.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "silhouette/forest_builder.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// One 16-byte unit of the stream; records are whole numbers of units.
struct alignas(16) StreamUnit {
  float f[4];
};

struct StreamNode {             // 3 units
  float front_apex[3];
  std::uint32_t skip;           // unit offset of the record after this subtree
  float back_apex[3];
  std::uint32_t edge_count;     // own edges, whose groups follow this record
  float scaled_axis[3];         // n / cos θ' ; zero when the node has no cones (never culled)
  std::uint32_t first_edge;     // lane of its first edge (index into edge_vertices / 2); its
                                // edges are lanes first_edge … first_edge + edge_count − 1
};

// Four edges, lane q = edge q of the group: left[k][q] is coefficient k (a, b, c, d) of the
// plane of the face holding src -> dst, right[k][q] of the face holding dst -> src.
struct StreamEdgeGroup {        // 8 units
  float left[4][4];
  float right[4][4];
};

// The nodes' cones once more, breadth first, for extract_silhouette's walk: the nodes of one
// level side by side and each node's children consecutive, so the nodes a level tests are known
// before any of them is loaded and are prefetched ahead of the tests, instead of each test
// waiting for the load its predecessor's verdict chose (the depth-first stream's skip). At a
// million faces that chain of cache misses was half a view (docs/benchmarks.md, "Extraction at a
// million faces"). Same floats as the node's stream record, so the same nodes are culled.
struct WavefrontNode {          // 48 bytes
  float front_apex[3];
  std::uint32_t first_child;    // index in FlatForest::wavefront of its first child
  float back_apex[3];
  std::uint32_t child_count;    // its children: first_child … first_child + child_count − 1
  float scaled_axis[3];
  std::uint32_t unit;           // its record in the stream, the node's edge groups after it
};

constexpr std::uint32_t kGroupLanes = 4;
inline std::uint32_t edge_groups(std::uint32_t edges) { return (edges + kGroupLanes - 1) / kGroupLanes; }

static_assert(sizeof(StreamNode) == 3 * sizeof(StreamUnit), "node record: 3 units");
static_assert(sizeof(StreamEdgeGroup) == 8 * sizeof(StreamUnit), "edge group: 8 units");
static_assert(sizeof(WavefrontNode) == 48, "wavefront node: 48 bytes");

struct FlatForest {
  std::vector<StreamUnit> stream;
  std::vector<std::uint32_t> edge_vertices;  // src, dst per lane (padding lanes: 0, 0)
  // Every node breadth first (roots 0 … roots − 1, then their children, …), or empty: then
  // extract_silhouette walks the stream depth first instead (the same edges, in the same order).
  std::vector<WavefrontNode> wavefront;
  std::size_t nodes = 0, edges = 0, roots = 0;
  std::size_t nodes_without_cones = 0;
  std::size_t max_depth = 0;
  double cones_s = 0;  // time to compute the exact cones (all threads)

  std::size_t bytes() const {
    return stream.size() * sizeof(StreamUnit) + edge_vertices.size() * 4 + wavefront.size() * sizeof(WavefrontNode);
  }
  const StreamNode& node_at(std::size_t unit) const;
  std::size_t next_record(std::size_t unit) const { return unit + 3 + 8 * std::size_t{edge_groups(node_at(unit).edge_count)}; }
};

// Flattens and computes every node's anchored cones over the faces of its subtree's edges, with
// the build's axis as second candidate. threads = 0: all cores. cancel: as in
// ForestBuildOptions (throws Cancelled).
FlatForest flatten_forest(const SilhouetteMesh& mesh, const SilhouetteForest& forest, unsigned threads = 0,
                          const CancelFlag* cancel = nullptr);

// Fills forest.wavefront from its stream and `nodes` (what flatten_forest does last; a forest
// read back from a file rebuilds it so instead of trusting a stored copy). The stream must be
// well formed: every skip beyond its record and within its parent's subtree, `nodes` records.
void build_wavefront(FlatForest& forest);

// The directed silhouette edges for a local float eye (eye_to_local), packed as in
// silhouette_mesh.h, written to out (room for every edge); returns how many. stats optional.
// The edges come in stream order (the nodes depth first, each node's lanes in order) whether
// the walk is the wavefront's or the stream's; tested_nodes counts the nodes whose cones were
// tested (a node is tested when no ancestor is culled: the same nodes for both walks).
// Thread-safe: the wavefront's work lists are per thread. The walk: the wavefront's when the
// stream holds at least kWavefrontStreamBytes (and the forest has its wavefront array), the
// stream's below, where the stream stays in the cache and the stream walk is the faster one
// (docs/benchmarks.md, "Extraction at a million faces"). The two below are the walks themselves.
std::size_t extract_silhouette(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                               ExtractionStats* stats = nullptr);
constexpr std::size_t kWavefrontStreamBytes = std::size_t{24} << 20;
std::size_t extract_silhouette_depth_first(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                                           ExtractionStats* stats = nullptr);
// The wavefront walk; a forest without its wavefront array is walked depth first instead.
std::size_t extract_silhouette_wavefront(const FlatForest& forest, const float eye[3], std::uint64_t* out,
                                         ExtractionStats* stats = nullptr);

}  // namespace silclip
