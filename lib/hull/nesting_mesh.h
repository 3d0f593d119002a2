// silclip — one mesh of the nesting check (hull/nesting_check.h) with what its exact tests need.
//
// What: the mesh's flat arrays as given (not copied), the face hierarchy (geom/face_bvh.h,
// exact boxes, leaves of 4 faces) with the scale figures the tests measure against, a
// degenerate flag per face (collinear corners, exactly: such a face bounds nothing), the sorted
// (edge, face) incidences, and whether the mesh is closed (every directed edge matched by its
// reverse, so that it bounds a solid and its winding number is an integer off the surface).
// The side of a point against a face's oriented plane is orient3d's exact sign.
// Internal to the nesting check (namespace nesting).
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/cancellation.h"
#include "geom/face_bvh.h"
#include "geom/robust_predicates.h"
#include "mesh/raw_mesh.h"

namespace silclip::nesting {

// An undirected edge of a mesh and a face that has it.
struct EdgeFace {
  std::uint32_t lo, hi, face;
};
inline bool edge_less(const EdgeFace& x, const EdgeFace& y) {
  return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
}

// Every directed edge (i, j) matched by as many (j, i).
bool is_closed(const RawMesh& m);

// Throws InputError (naming the mesh "outer" or "inner") when an array size is not a multiple
// of 3, a coordinate is not finite or an index is out of range.
void validate(const RawMesh& m, const char* name);

// The distinct undirected edges (lo, hi), sorted.
std::vector<std::pair<std::uint32_t, std::uint32_t>> unique_edges(const RawMesh& m);

// The face hierarchy of one mesh: box queries are exact filters; segment queries (for long
// rays) pad the boxes by 1e-9 of the diagonal plus 16 ulps of the largest coordinate, far more
// than the rounding of the slab test.
class Hierarchy {
 public:
  Hierarchy(const double* positions, const std::uint32_t* triangles, std::size_t face_count,
            unsigned threads, const CancelFlag* cancel);

  bool empty() const { return tree_.empty(); }
  const FaceBvh::Node& root() const { return tree_.root(); }
  double diagonal() const { return diagonal_; }
  double max_abs() const { return max_abs_; }  // the largest |coordinate| of a face corner

  // visit(face) for every face whose closed box meets the closed box [lo, hi]; visit returns
  // false to stop. Returns false when stopped.
  template <class Visit>
  bool query_box(const double lo[3], const double hi[3], Visit&& visit) const {
    return tree_.query_box(lo, hi, visit);
  }
  // visit(face) for every face whose padded box the segment [a, b] may meet (a superset).
  template <class Visit>
  bool query_segment(const double a[3], const double b[3], Visit&& visit) const {
    return tree_.query_segment(a, b, margin_, visit);
  }

 private:
  FaceBvh tree_;
  double max_abs_ = 0, diagonal_ = 0, margin_ = 0;
};

struct Mesh {
  const double* positions = nullptr;
  const std::uint32_t* triangles = nullptr;
  std::size_t vertex_count = 0, face_count = 0;
  std::vector<std::uint8_t> degenerate;  // corners collinear: the face bounds nothing
  std::vector<EdgeFace> edge_faces;      // sorted
  bool closed = false;                   // every directed edge matched by its reverse
  Hierarchy hierarchy;

  Mesh(const RawMesh& m, unsigned threads, const CancelFlag* cancel);

  const double* p(std::uint32_t v) const { return positions + 3 * static_cast<std::size_t>(v); }
  const std::uint32_t* face(std::uint32_t f) const { return triangles + 3 * static_cast<std::size_t>(f); }
  bool has_directed(std::uint32_t f, std::uint32_t i, std::uint32_t j) const {
    const std::uint32_t* t = face(f);
    for (int c = 0; c < 3; ++c)
      if (t[c] == i && t[(c + 1) % 3] == j) return true;
    return false;
  }
  // Sign of x against the oriented plane of face f: +1 outside, -1 inside, 0 on it.
  int side(std::uint32_t f, const double x[3]) const {
    const std::uint32_t* t = face(f);
    return orient3d(p(t[0]), p(t[1]), p(t[2]), x);
  }
  // The corner of face f that is neither a nor b, for a face with the edge (a, b).
  std::uint32_t apex(std::uint32_t f, std::uint32_t a, std::uint32_t b) const {
    const std::uint32_t* t = face(f);
    for (int c = 0; c < 3; ++c)
      if (t[c] != a && t[c] != b) return t[c];
    return t[0];
  }
  // For vertices c and d coplanar with the edge (a, b), c off its line: c and d strictly on
  // opposite sides of the line a b, judged in the first coordinate projection in which a b c
  // does not degenerate. False for c and d on one side, or lying on each other (a fold).
  bool opposite_across(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    for (int axis = 0; axis < 3; ++axis) {
      const int sc = orient2d_projected(p(a), p(b), p(c), axis);
      if (sc != 0) return sc * orient2d_projected(p(a), p(b), p(d), axis) < 0;
    }
    return false;
  }
};

}  // namespace silclip::nesting
