// silclip — one-sided distances between two surfaces, by closest points (the nesting
// inspector's "how loose" and its gap map, hull/nesting_inspection.h).
//
// What: SurfaceDistance answers the distance from a point to a mesh's surface and the nearest
// point, through the face hierarchy (geom/face_bvh.h, FaceBvh::closest, exact double boxes),
// each distance computed relative to the query point (geom/point_triangle.h), so it keeps its
// precision far from the origin and at any scale. one_sided_distance samples the surface of
// `from` — its vertices, each face's centroid and `samples_per_face` points uniform on the face
// (splitmix64 seeded by the face, so the same on every run and thread count) — and gives the
// largest distance to `to` and the area-weighted mean (each face's samples, corners included,
// averaged and weighted by its area), and the distance of every vertex of `from`.
// Not Embree's rtcPointQuery (lib/bake/original_sampler): measured on the closed bunny (69,674
// faces) and its 500-face outer hull, 2-core machine, seconds, this hierarchy / Embree: the
// bunny's 34,839 vertices against the hull 0.034–0.045 / 0.027–0.038 (builds 0.0001 / 0.0005),
// the hull's 752 vertices and centroids against the bunny 0.002–0.004 / 0.002–0.003 (builds
// 0.03–0.08 / 0.06–0.08) — the same within the noise — while Embree's float coordinates are
// absolute: 7e-9 off here, and about 0.06 at 1e6 from the origin, where this stays exact to a
// few ulps of the distance.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cancellation.h"
#include "geom/face_bvh.h"
#include "mesh/raw_mesh.h"

namespace silclip {

class SurfaceDistance {
 public:
  // `to` must outlive this; every index valid, coordinates finite.
  SurfaceDistance(const RawMesh& to, unsigned threads, const CancelFlag* cancel);
  // The distance from p to the surface; nearest (when not null) receives the nearest point and
  // face its face. +infinity (face untouched) for a mesh without faces.
  double distance(const double p[3], double nearest[3] = nullptr, std::uint32_t* face = nullptr) const;
  // out[i] = distance(points + 3i) for i < n, on `threads` workers.
  void distances(const double* points, std::size_t n, double* out, unsigned threads,
                 const CancelFlag* cancel) const;
  // The mesh distances are measured to (hull/deviation_bound.h bounds by its faces).
  const RawMesh& mesh() const { return to_; }

 private:
  const RawMesh& to_;
  FaceBvh bvh_;
};

// Point s (0 ≤ s < count) of face (A, B, C)'s samples: s = 0 the centroid, s ≥ 1 uniform
// barycentric points from splitmix64 seeded by (seed, face).
void face_sample(const double A[3], const double B[3], const double C[3], std::uint64_t seed,
                 std::size_t face, int s, double out[3]);

struct OneSidedDistance {
  double max = 0, mean = 0;
  double max_point[3] = {0, 0, 0};  // the sample of `from` where max is reached
  std::vector<double> vertex_distance;  // per vertex of `from`
  std::size_t samples = 0;
};

OneSidedDistance one_sided_distance(const RawMesh& from, const SurfaceDistance& to,
                                    int samples_per_face, std::uint64_t seed, unsigned threads,
                                    const CancelFlag* cancel);

}  // namespace silclip
