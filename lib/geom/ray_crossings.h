// silclip — the faces a segment from the eye crosses, counted exactly: the winding number of a
// closed mesh's silhouette about one line of sight.
//
// Why: seen from an eye outside a closed, consistently oriented mesh, the directed silhouette
// edges (front-facing face on their left, silhouette_mesh.h) are the boundary of the
// front-facing faces' projection, so their winding number about a line of sight is the number
// of front-facing faces it crosses (each front face projects counter-clockwise and covers the
// point once). Culled extraction (stencil/culled_contours.h) needs that number at one pixel to
// restore the winding that the edges it left out would have given.
//
// Exact: candidates from the face hierarchy (geom/face_bvh.h, exact double boxes, padded), then
// for each face a, b, c the segment [e, f] crosses its interior iff orient3d(a, b, c, e) and
// orient3d(a, b, c, f) have opposite non-zero signs and orient3d(e, f, a, b), (e, f, b, c),
// (e, f, c, a) share one non-zero sign (geom/robust_predicates.h). A segment through an edge, a
// vertex or a face's plane at an endpoint decides nothing: the answer is then "degenerate" and
// the caller picks another line of sight.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geom/face_bvh.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct RayCrossings {
  int front = 0;        // faces crossed whose front side faces e (orient3d(a, b, c, e) > 0)
  int back = 0;         // faces crossed that e sees from behind
  bool degenerate = false;  // the segment touches an edge or a vertex, or an endpoint lies on a face's plane
  // The faces crossed, each with +1 (seen from e in front) or −1: for a caller whose facing
  // predicate is not the exact one (the silhouette's float planes).
  std::vector<std::uint32_t> faces;
  std::vector<int> sides;
};

// `bvh` built over `mesh` (FaceBvh::build of its positions and triangles).
RayCrossings ray_crossings(const FaceBvh& bvh, const RawMesh& mesh, const double e[3], const double f[3]);

}  // namespace silclip
