// silclip — generalised winding numbers of triangle meshes.
//
// Jacobson, Kavan, Sorkine-Hornung, "Robust Inside-Outside Segmentation using Generalized
// Winding Numbers" (SIGGRAPH 2013): the winding number of a triangle mesh at a point q is
//     w(q) = (1 / 4π) Σ_f Ω_f(q),
// Ω_f the signed solid angle of face f seen from q, positive when q sees the face's back (the
// inside of a counter-clockwise-outward face). For a closed, consistently oriented mesh w is an
// integer off the surface (1 inside, 0 outside, more where the mesh wraps around q several
// times); on the surface it is the fraction of directions that point inside (1/2 on a face,
// the interior dihedral angle / 2π on an edge, the interior solid angle / 4π at a vertex). For
// an open mesh it varies smoothly and w >= 1/2 is the paper's inside test (positive winding
// rule). The silhouette-clipping hull checker (Sander et al. 2000, §3: M^0 ⊇ … ⊇ M^n) reads it.
//
// Ω_f by Van Oosterom and Strackee, "The solid angle of a plane triangle" (IEEE Trans. Biomed.
// Eng. 1983), in its atan2 form, with a = A - q, b = B - q, c = C - q:
//     tan(Ω/2) = det[a b c] / (|a||b||c| + (a·b)|c| + (b·c)|a| + (c·a)|b|).
// Everything is computed from the corner positions minus q, so a mesh far from the origin
// (translated by 1e6) or at any scale keeps its relative precision. A face whose plane contains
// q (det exactly 0: q on the face, or in its plane) contributes 0, the principal value.
//
// Precision and `near_surface`: the sum is accurate to about 1e-12 except where q lies on a
// face or within rounding distance of one. There the sign of det decides between Ω ≈ +2π and
// Ω ≈ -2π, so w may be off by ±1, and close to a face's edge or corner the angle itself is ill
// conditioned. The functions report that case: near_surface is set when some face f has
//   |det| <= 1e-14 |a||b||c| and denominator <= 0   (q within rounding of f's plane, over f), or
//   |det|, |denominator| <= 1e-11 |a||b||c|         (q within about 1e-11 of f's edge or corner,
//                                                   relative to f's size, or on it).
// Every point exactly on the surface is flagged; a flagged point needs an exact test (see
// hull/nesting_check.h), an unflagged point's w can be trusted to well under 1e-3.
//
// Inputs: positions x y z per vertex; triangles 3 vertex indices per face (counter-clockwise
// seen from outside), face_count faces; every index must be a valid vertex and every coordinate
// finite with magnitude below about 1e30 (|a||b||c| must not overflow). Nothing is allocated by
// the single-point functions; the batched one allocates its hierarchy once.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/cancellation.h"

namespace silclip {

// Signed solid angle of triangle (A, B, C) seen from q, in [-2π, 2π]. `near_surface`, when not
// null, is set to true (never reset to false) in the case described above.
double solid_angle(const double A[3], const double B[3], const double C[3], const double q[3],
                   bool* near_surface = nullptr);

// Winding number of the mesh at q, by brute force over all faces: O(face_count).
double winding_number(const double* positions, const std::uint32_t* triangles,
                      std::size_t face_count, const double q[3], bool* near_surface = nullptr);

struct WindingNumberOptions {
  // Worker threads (geom/parallel_for.h): 0 means all cores; never more than the machine's
  // cores, nor more than one per 256 queries.
  unsigned threads = 0;
  // Set from another thread: the queries stop between chunks of 256 and the call throws
  // Cancelled. Null: never cancelled.
  const CancelFlag* cancel = nullptr;
  // Jacobson et al. 2013, §3.2, hierarchical evaluation: the face hierarchy (geom/face_bvh.h,
  // leaves of 8 faces); for a node whose box does not contain q, the node's faces S are replaced by a cap C
  // with the same boundary curve (a fan of triangles from one boundary vertex over S's
  // boundary edges). S − C is a closed chain inside the box, whose winding number at q is 0, so
  // w_S(q) = w_C(q) exactly (0 when S is closed); used where C has fewer triangles than S. The
  // answer equals brute force up to rounding (about 1e-12), and near_surface refers to the
  // mesh's own faces only: a cap triangle near q makes the evaluation open the node instead.
  // false: brute force O(face_count) per query.
  bool hierarchical = true;
};

// Winding numbers at query_count points (queries: x y z each) into winding[query_count]; when
// near_surface is not null, near_surface[i] is 1 for the flagged queries and 0 otherwise. The
// result does not depend on the thread count. Cost: hierarchy O(F log F) (0.3 s for 188k
// faces); each query O(F) brute force (about 20 ns per face), less hierarchical — the more of
// the mesh lies in compact patches away from q, the less: 282,620 points on the holes3 model
// against its tight 2,000-face hull 4.1 s instead of 7.8 s on 2 cores, the bunny's 105,398
// points in a 1,280-face sphere 0.32 s instead of 1.54 s.
void winding_numbers(const double* positions, const std::uint32_t* triangles,
                     std::size_t face_count, const double* queries, std::size_t query_count,
                     double* winding, std::uint8_t* near_surface = nullptr,
                     const WindingNumberOptions& options = {});

}  // namespace silclip
