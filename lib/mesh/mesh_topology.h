// silclip — the topology of a cleaned triangle soup, judged on flat arrays before OpenMesh sees
// it (OpenMesh would silently split a non-manifold edge by duplicating vertices).
//
// Silhouette clipping needs a closed, consistently oriented, manifold surface: every edge in
// exactly two faces that use it in opposite directions, and the faces around every vertex one
// single fan. This reports each property, the first offender of each (for a one-line error),
// the boundary loops as vertex cycles, the connected components and the genus
// g = (2C − B − χ)/2 with χ = V − E + F, C components and B boundary loops.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/raw_mesh.h"

namespace silclip {

struct TopologyReport {
  std::size_t vertices = 0, faces = 0, edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t non_manifold_edges = 0;    // edges in more than two faces
  std::size_t misoriented_edges = 0;     // interior edges used twice in the same direction
  std::size_t non_manifold_vertices = 0; // vertices whose faces form more than one fan
  std::size_t components = 0;
  long long euler_characteristic = 0;
  long long genus = 0;                   // meaningful when manifold and oriented
  // Each loop lists its vertices in the direction of the faces' boundary edges.
  std::vector<std::vector<std::uint32_t>> boundary_loops;
  // The first offender of each kind, ready for a message ("" when there is none).
  std::string first_non_manifold_edge, first_misoriented_edge, first_non_manifold_vertex;

  bool edge_manifold() const { return non_manifold_edges == 0; }
  bool vertex_manifold() const { return non_manifold_vertices == 0; }
  bool manifold() const { return edge_manifold() && vertex_manifold(); }
  bool oriented() const { return misoriented_edges == 0; }
  bool closed() const { return boundary_edges == 0; }
  std::vector<std::size_t> boundary_loop_lengths() const;
};

TopologyReport analyze_topology(const RawMesh& mesh);

}  // namespace silclip
