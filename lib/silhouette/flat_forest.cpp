// silclip — flattening the forest and computing its nodes' anchored cones (see flat_forest.h).
#include "silhouette/flat_forest.h"

#include <algorithm>
#include <atomic>
#include <new>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "core/huge_pages.h"
#include "geom/parallel_for.h"
#include "silhouette/anchored_cones.h"

namespace silclip {

const StreamNode& FlatForest::node_at(std::size_t unit) const {
  return *std::launder(reinterpret_cast<const StreamNode*>(&stream[unit]));
}

namespace {

// The build-time view of one node: its place in depth-first order and its own edges.
struct OrderedNode {
  std::uint32_t skip;        // index (in nodes) after the subtree
  std::uint32_t edge_begin;  // own edges: [edge_begin, edge_end) of edge_order
  std::uint32_t edge_end;
  float front_apex[3], back_apex[3], scaled_axis[3];
};

}  // namespace

FlatForest flatten_forest(const SilhouetteMesh& mesh, const SilhouetteForest& forest, unsigned threads,
                          const CancelFlag* cancel) {
  FlatForest out;
  std::vector<OrderedNode> nodes;
  // Depth-first order, iteratively (adoption chains can be deep). source[i]: the forest node of
  // flat node i.
  std::vector<std::uint32_t> source;
  std::vector<std::uint32_t> edge_order;
  struct Frame {
    std::uint32_t node, flat, next_child, depth;
  };
  std::vector<Frame> stack;
  out.roots = forest.roots.size();
  for (std::uint32_t root : forest.roots) {
    auto open = [&](std::uint32_t n, std::uint32_t depth) {
      const std::uint32_t flat = static_cast<std::uint32_t>(source.size());
      source.push_back(n);
      OrderedNode fn{};
      fn.edge_begin = static_cast<std::uint32_t>(edge_order.size());
      for (std::uint32_t e : forest.node_edges[n]) edge_order.push_back(e);
      fn.edge_end = static_cast<std::uint32_t>(edge_order.size());
      nodes.push_back(fn);
      out.max_depth = std::max<std::size_t>(out.max_depth, depth + 1);
      stack.push_back({n, flat, 0, depth});
    };
    open(root, 0);
    while (!stack.empty()) {
      Frame& f = stack.back();
      const auto& ch = forest.node_children[f.node];
      if (f.next_child < ch.size()) {
        const std::uint32_t c = ch[f.next_child++];
        open(c, f.depth + 1);
      } else {
        nodes[f.flat].skip = static_cast<std::uint32_t>(nodes.size());
        stack.pop_back();
      }
    }
  }
  const std::size_t nn = nodes.size(), ne = edge_order.size();

  // The cones: node i's cluster is every face of the edges in [edge_begin[i], end of subtree).
  const auto t0 = std::chrono::steady_clock::now();
  ParallelOptions parallel;
  parallel.threads = threads;
  parallel.cancel = cancel;  // polled before every node: the cones stay complete or the call throws
  std::atomic<std::size_t> without{0};
  struct Scratch {
    std::vector<std::uint32_t> stamp, faces;
  };
  std::vector<Scratch> scratch(parallel_workers(nn, parallel));
  parallel_for_workers(nn, parallel, [&](std::size_t i, unsigned worker) {
    Scratch& sc = scratch[worker];
    if (sc.stamp.empty()) sc.stamp.assign(mesh.face_count(), 0xffffffffu);
    std::vector<std::uint32_t>& stamp = sc.stamp;
    std::vector<std::uint32_t>& faces = sc.faces;
    OrderedNode& fn = nodes[i];
    const std::uint32_t end = fn.skip < nn ? nodes[fn.skip].edge_begin : static_cast<std::uint32_t>(ne);
    faces.clear();
    for (std::uint32_t j = fn.edge_begin; j < end; ++j)
      for (int s = 0; s < 2; ++s) {
        const std::uint32_t f = mesh.edge_faces[2 * edge_order[j] + s];
        if (stamp[f] != i) stamp[f] = static_cast<std::uint32_t>(i), faces.push_back(f);
      }
    const double* hint = forest.node_axis.empty() ? nullptr : &forest.node_axis[3 * source[i]];
    const AnchoredCones c =
        compute_anchored_cones(mesh.planes.data(), mesh.centroids.data(), faces.data(), faces.size(), hint);
    if (!c.valid) {
      for (int k = 0; k < 3; ++k) fn.front_apex[k] = fn.back_apex[k] = fn.scaled_axis[k] = 0.0f;
      ++without;
      return;
    }
    const double inv = 1.0 / std::cos(c.theta_stored);
    for (int k = 0; k < 3; ++k) {
      fn.front_apex[k] = static_cast<float>(c.front_apex[k]);
      fn.back_apex[k] = static_cast<float>(c.back_apex[k]);
      fn.scaled_axis[k] = static_cast<float>(c.axis[k] * inv);
    }
  });
  out.nodes_without_cones = without.load();
  out.cones_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The stream: node record, its edge groups, its children's subtrees (skips converted to units).
  std::vector<std::uint32_t> unit_of(nn + 1), lane_of(nn + 1);
  std::size_t units = 0, lanes = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    unit_of[i] = static_cast<std::uint32_t>(units);
    lane_of[i] = static_cast<std::uint32_t>(lanes);
    const std::uint32_t groups = edge_groups(nodes[i].edge_end - nodes[i].edge_begin);
    units += 3 + 8 * std::size_t{groups};
    lanes += kGroupLanes * std::size_t{groups};
  }
  unit_of[nn] = static_cast<std::uint32_t>(units);
  resize_on_huge_pages(out.stream, units);
  resize_on_huge_pages(out.edge_vertices, 2 * lanes);
  for (std::size_t i = 0; i < nn; ++i) {
    const OrderedNode& n = nodes[i];
    StreamNode* sn = new (&out.stream[unit_of[i]]) StreamNode;
    for (int k = 0; k < 3; ++k) {
      sn->front_apex[k] = n.front_apex[k];
      sn->back_apex[k] = n.back_apex[k];
      sn->scaled_axis[k] = n.scaled_axis[k];
    }
    sn->skip = unit_of[n.skip];
    sn->edge_count = n.edge_end - n.edge_begin;
    sn->first_edge = lane_of[i];
    StreamEdgeGroup* se = nullptr;
    for (std::uint32_t j = 0; j < sn->edge_count; ++j) {
      const std::uint32_t q = j % kGroupLanes;
      if (q == 0) se = new (&out.stream[unit_of[i] + 3 + 8 * (j / kGroupLanes)]) StreamEdgeGroup{};  // zero lanes
      const std::uint32_t e = edge_order[n.edge_begin + j];
      for (int k = 0; k < 4; ++k) {
        se->left[k][q] = mesh.planes[4 * mesh.edge_faces[2 * e] + k];
        se->right[k][q] = mesh.planes[4 * mesh.edge_faces[2 * e + 1] + k];
      }
      out.edge_vertices[2 * (lane_of[i] + j)] = mesh.edge_vertices[2 * e];
      out.edge_vertices[2 * (lane_of[i] + j) + 1] = mesh.edge_vertices[2 * e + 1];
    }
  }
  out.nodes = nn;
  out.edges = ne;
  build_wavefront(out);
  return out;
}

void build_wavefront(FlatForest& f) {
  // Breadth first over the stream's depth-first records: a record's children start right after
  // its own edge groups, and each child's skip is its next sibling while inside the parent's
  // subtree; the roots follow each other by their skips from unit 0.
  std::vector<std::uint32_t> order;  // stream unit of each wavefront node
  order.reserve(f.nodes);
  const std::size_t end = f.stream.size();
  for (std::size_t u = 0; u < end; u = f.node_at(u).skip) order.push_back(static_cast<std::uint32_t>(u));
  resize_on_huge_pages(f.wavefront, f.nodes);
  for (std::size_t head = 0; head < order.size(); ++head) {
    const std::uint32_t u = order[head];
    const StreamNode& n = f.node_at(u);
    WavefrontNode& w = f.wavefront[head];
    for (int k = 0; k < 3; ++k) {
      w.front_apex[k] = n.front_apex[k];
      w.back_apex[k] = n.back_apex[k];
      w.scaled_axis[k] = n.scaled_axis[k];
    }
    w.unit = u;
    w.first_child = static_cast<std::uint32_t>(order.size());
    w.child_count = 0;
    for (std::size_t c = f.next_record(u); c < n.skip; c = f.node_at(c).skip)
      order.push_back(static_cast<std::uint32_t>(c)), ++w.child_count;
  }
}

}  // namespace silclip
