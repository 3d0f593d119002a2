#include "hull/one_sided_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/parallel_for.h"
#include "geom/splitmix64.h"

namespace silclip {

namespace {

const double* corner(const RawMesh& m, std::size_t f, int c) {
  return &m.positions[3 * static_cast<std::size_t>(m.triangles[3 * f + static_cast<std::size_t>(c)])];
}

double triangle_area(const double* A, const double* B, const double* C) {
  const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]};
  const double v[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

}  // namespace

SurfaceDistance::SurfaceDistance(const RawMesh& to, unsigned threads, const CancelFlag* cancel) : to_(to) {
  FaceBvhOptions o;
  o.threads = threads;
  o.cancel = cancel;
  bvh_.build(to.positions.data(), to.triangles.data(), to.face_count(), o);
}

double SurfaceDistance::distance(const double p[3], double nearest[3], std::uint32_t* face) const {
  const FaceBvh::Closest c = bvh_.closest(p, to_.positions.data(), to_.triangles.data());
  if (c.face == std::numeric_limits<std::uint32_t>::max()) return std::numeric_limits<double>::infinity();
  if (face) *face = c.face;
  if (nearest) {
    const double* A = corner(to_, c.face, 0);
    const double* B = corner(to_, c.face, 1);
    const double* C = corner(to_, c.face, 2);
    for (int k = 0; k < 3; ++k) nearest[k] = A[k] + c.u * (B[k] - A[k]) + c.v * (C[k] - A[k]);
  }
  return std::sqrt(c.distance2);
}

void SurfaceDistance::distances(const double* points, std::size_t n, double* out, unsigned threads,
                                const CancelFlag* cancel) const {
  parallel_for(n, chunked_options(threads, cancel, 1024), [&](std::size_t i) { out[i] = distance(points + 3 * i); });
}

void face_sample(const double A[3], const double B[3], const double C[3], std::uint64_t seed, std::size_t face,
                 int s, double out[3]) {
  double beta = 1.0 / 3, gamma = 1.0 / 3;
  if (s > 0) {
    std::uint64_t state = seed ^ (0x9E3779B97F4A7C15ull * (face + 1));
    for (int k = 1; k <= s; ++k) {  // the s-th pair of the face's sequence: uniform on the triangle
      const double r1 = std::sqrt(splitmix64_uniform01(state)), r2 = splitmix64_uniform01(state);
      beta = r1 * (1 - r2);
      gamma = r1 * r2;
    }
  }
  for (int k = 0; k < 3; ++k) out[k] = A[k] + (beta * (B[k] - A[k]) + gamma * (C[k] - A[k]));
}

OneSidedDistance one_sided_distance(const RawMesh& from, const SurfaceDistance& to, int samples_per_face,
                                    std::uint64_t seed, unsigned threads, const CancelFlag* cancel) {
  OneSidedDistance r;
  const std::size_t nv = from.vertex_count(), nf = from.face_count();
  const int per_face = 1 + std::max(0, samples_per_face);
  r.vertex_distance.assign(nv, 0.0);
  to.distances(from.positions.data(), nv, r.vertex_distance.data(), threads, cancel);
  // Per face: the largest of its own samples (not its corners) and where, and the mean of all.
  struct FaceResult {
    double max = -1, sum = 0, area = 0;
    double point[3] = {0, 0, 0};
  };
  std::vector<FaceResult> faces(nf);
  parallel_for(nf, chunked_options(threads, cancel, 256), [&](std::size_t f) {
    const double *A = corner(from, f, 0), *B = corner(from, f, 1), *C = corner(from, f, 2);
    FaceResult& fr = faces[f];
    fr.area = triangle_area(A, B, C);
    for (int c = 0; c < 3; ++c) fr.sum += r.vertex_distance[from.triangles[3 * f + static_cast<std::size_t>(c)]];
    for (int s = 0; s < per_face; ++s) {
      double q[3];
      face_sample(A, B, C, seed, f, s, q);
      const double d = to.distance(q);
      fr.sum += d;
      if (d > fr.max) {
        fr.max = d;
        std::copy(q, q + 3, fr.point);
      }
    }
  });
  // Reduced in index order: the same on any thread count.
  double weighted = 0, area = 0, plain = 0;
  r.max = -1;
  for (std::size_t v = 0; v < nv; ++v)
    if (r.vertex_distance[v] > r.max) {
      r.max = r.vertex_distance[v];
      std::copy(&from.positions[3 * v], &from.positions[3 * v] + 3, r.max_point);
    }
  for (std::size_t f = 0; f < nf; ++f) {
    const double mean = faces[f].sum / (3 + per_face);
    weighted += faces[f].area * mean;
    area += faces[f].area;
    plain += mean;
    if (faces[f].max > r.max) {
      r.max = faces[f].max;
      std::copy(faces[f].point, faces[f].point + 3, r.max_point);
    }
  }
  r.max = std::max(r.max, 0.0);
  r.mean = area > 0 ? weighted / area : nf ? plain / static_cast<double>(nf) : 0.0;
  r.samples = nv + nf * static_cast<std::size_t>(per_face);
  return r;
}

}  // namespace silclip
