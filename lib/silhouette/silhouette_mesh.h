// silclip — the dense mesh as silhouette extraction sees it (paper §5): one float plane per
// face and one record per edge, in coordinates relative to the bounding-sphere centre.
//
// The classification that decides everything: face f is front-facing from eye p iff
//     a_f·p_x + b_f·p_y + c_f·p_z + d_f > 0        (float, in this order, no FMA)
// with (a, b, c, d) the face's unit normal and offset rounded to float once, here, and p the eye
// rounded to float once, relative to the centre (eye_to_local). Both the forest and the brute
// force call face_front() or the same expression on the same floats, so they agree bit for bit;
// the forest's cones are built against these float planes (anchored_cones.h), not the doubles.
// Recentring keeps |p| and |d| near the model's radius, so float rounding is relative to R.
//
// Edge e joins face_left (the face that holds the half-edge src -> dst, counter-clockwise
// from outside) and face_right (the face that holds dst -> src). Its directed silhouette edge is
// src -> dst when the left face is front-facing and the right one is not, dst -> src for the
// opposite. Packed as (source | target << 32) for output and comparison.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/raw_mesh.h"

namespace silclip {

struct SilhouetteMesh {
  double centre[3] = {0, 0, 0};  // bounding-sphere centre (the box centre)
  double radius = 0;             // largest distance from the centre to a vertex
  std::size_t vertex_count = 0;
  std::vector<float> planes;               // 4 per face: unit normal, offset (relative to centre)
  std::vector<double> centroids;           // 3 per face, relative to centre (build time only)
  std::vector<std::uint32_t> edge_faces;   // 2 per edge: face_left, face_right
  std::vector<std::uint32_t> edge_vertices;  // 2 per edge: src, dst
  std::size_t degenerate_faces = 0;        // zero normal: plane (0,0,0,0), never front-facing

  std::size_t face_count() const { return planes.size() / 4; }
  std::size_t edge_count() const { return edge_faces.size() / 2; }
};

// Throws InputError when the mesh is not closed and manifold (every edge in two faces, used in
// opposite directions).
SilhouetteMesh make_silhouette_mesh(const RawMesh& mesh);

// The eye in the mesh's local float frame; the only rounding of the eye either path sees.
void eye_to_local(const SilhouetteMesh& m, const double eye[3], float local[3]);

inline bool face_front(const float* plane, const float* eye) {
  return plane[0] * eye[0] + plane[1] * eye[1] + plane[2] * eye[2] + plane[3] > 0.0f;
}

inline std::uint64_t pack_directed_edge(std::uint32_t src, std::uint32_t dst) {
  return static_cast<std::uint64_t>(src) | (static_cast<std::uint64_t>(dst) << 32);
}
inline std::uint32_t directed_source(std::uint64_t e) { return static_cast<std::uint32_t>(e); }
inline std::uint32_t directed_target(std::uint64_t e) { return static_cast<std::uint32_t>(e >> 32); }

// Counters of one extraction (forest or brute force).
struct ExtractionStats {
  std::size_t silhouette_edges = 0;
  std::size_t tested_edges = 0;
  std::size_t tested_nodes = 0;
};

}  // namespace silclip
