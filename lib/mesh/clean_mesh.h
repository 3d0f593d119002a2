// silclip — cleaning a RawMesh before its topology is judged.
//
// In this order, each step counted: non-finite coordinates and out-of-range indices rejected
// (InputError naming the vertex or face); unreferenced vertices dropped; coincident vertices
// welded (exactly equal positions, or within weld_epsilon × bounding-box diagonal); zero-area
// faces removed (a repeated corner after welding, or three exactly collinear corners by an exact
// predicate — slivers of tiny but non-zero area are kept); vertices left unreferenced by that
// removal dropped too. Per-vertex and per-corner attributes follow their vertices and corners.
#pragma once
#include <cstddef>

#include "mesh/raw_mesh.h"

namespace silclip {

// The weld epsilon's range. Below kMinWeldEpsilon (2^-40 of the diagonal, about 9e-13) the
// weld grid would need more than 2^40 cells per axis and doubles barely tell such points apart:
// refused, with 0 (exact welding) as the remedy. Above kMaxWeldEpsilon everything welds.
constexpr double kMinWeldEpsilon = 1e-12;
constexpr double kMaxWeldEpsilon = 0.1;

struct CleanOptions {
  double weld_epsilon = 0.0;  // relative to the bounding-box diagonal; 0 welds exact duplicates only
};

struct CleanReport {
  std::size_t input_vertices = 0, input_faces = 0;
  std::size_t unreferenced_vertices_removed = 0;
  std::size_t vertices_welded = 0;           // vertices merged into another one
  std::size_t degenerate_faces_removed = 0;  // zero-area faces
};

CleanReport clean_mesh(RawMesh& mesh, const CleanOptions& options = {});

// Keeps the vertices with keep[v] set, renumbers the faces; returns how many were dropped.
// Faces must not refer to a dropped vertex.
std::size_t compact_vertices(RawMesh& mesh, const std::vector<bool>& keep);

}  // namespace silclip
