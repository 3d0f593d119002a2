// silclip — building the float planes and edge records of silhouette_mesh.h.
#include "silhouette/silhouette_mesh.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/half_edges.h"
#include "core/input_error.h"

namespace silclip {

SilhouetteMesh make_silhouette_mesh(const RawMesh& mesh) {
  SilhouetteMesh m;
  const std::size_t nv = mesh.vertex_count(), nf = mesh.face_count();
  if (nf == 0) throw InputError("silhouette extraction needs a mesh with faces");
  const double* P = mesh.positions.data();
  double lo[3] = {P[0], P[1], P[2]}, hi[3] = {P[0], P[1], P[2]};
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], P[3 * v + k]), hi[k] = std::max(hi[k], P[3 * v + k]);
  for (int k = 0; k < 3; ++k) m.centre[k] = 0.5 * (lo[k] + hi[k]);
  double r2 = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (P[3 * v + k] - m.centre[k]) * (P[3 * v + k] - m.centre[k]);
    r2 = std::max(r2, s);
  }
  m.radius = std::sqrt(r2);
  m.vertex_count = nv;

  m.planes.resize(4 * nf);
  m.centroids.resize(3 * nf);
  const std::uint32_t* T = mesh.triangles.data();
  for (std::size_t f = 0; f < nf; ++f) {
    double q[3][3];
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) q[c][k] = P[3 * T[3 * f + c] + k] - m.centre[k];
    const double u[3] = {q[1][0] - q[0][0], q[1][1] - q[0][1], q[1][2] - q[0][2]};
    const double w[3] = {q[2][0] - q[0][0], q[2][1] - q[0][1], q[2][2] - q[0][2]};
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float* pl = &m.planes[4 * f];
    for (int k = 0; k < 3; ++k) m.centroids[3 * f + k] = (q[0][k] + q[1][k] + q[2][k]) / 3.0;
    if (!(len > 0) || !std::isfinite(len)) {
      pl[0] = pl[1] = pl[2] = pl[3] = 0.0f;
      ++m.degenerate_faces;
      continue;
    }
    for (double& x : n) x /= len;
    // The offset through the centroid: the plane's best float representative of all three corners.
    double d = 0;
    for (int k = 0; k < 3; ++k) d -= n[k] * (q[0][k] + q[1][k] + q[2][k]) / 3.0;
    for (int k = 0; k < 3; ++k) pl[k] = static_cast<float>(n[k]);
    pl[3] = static_cast<float>(d);
  }

  const HalfEdgeIndex ix = index_half_edges(T, nf);
  const std::size_t ne = ix.edge_count();
  m.edge_faces.reserve(2 * ne);
  m.edge_vertices.reserve(2 * ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const std::uint32_t h = ix.order[ix.run_start[e]];
    const std::int64_t o = ix.opposite[h];
    if (o < 0 || ix.run_start[e + 1] - ix.run_start[e] != 2) {
      const std::uint32_t a = T[h], b = T[he_next(h)];
      throw InputError("silhouette extraction needs a closed manifold mesh: edge " + std::to_string(a + 1) + "-" +
                       std::to_string(b + 1) + " (counting from 1) is not shared by exactly two faces; pass --close-holes");
    }
    m.edge_faces.push_back(static_cast<std::uint32_t>(h / 3));
    m.edge_faces.push_back(static_cast<std::uint32_t>(o / 3));
    m.edge_vertices.push_back(T[h]);
    m.edge_vertices.push_back(T[he_next(h)]);
  }
  return m;
}

void eye_to_local(const SilhouetteMesh& m, const double eye[3], float local[3]) {
  for (int k = 0; k < 3; ++k) local[k] = static_cast<float>(eye[k] - m.centre[k]);
}

}  // namespace silclip
