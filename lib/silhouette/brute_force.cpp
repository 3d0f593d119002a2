// silclip — brute-force silhouette extraction (see brute_force.h).
#include "silhouette/brute_force.h"

namespace silclip {

BruteForceSilhouette::BruteForceSilhouette(const SilhouetteMesh& mesh) {
  const std::size_t nf = mesh.face_count(), ne = mesh.edge_count();
  a_.resize(nf), b_.resize(nf), c_.resize(nf), d_.resize(nf), front_.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    a_[f] = mesh.planes[4 * f], b_[f] = mesh.planes[4 * f + 1];
    c_[f] = mesh.planes[4 * f + 2], d_[f] = mesh.planes[4 * f + 3];
  }
  edge_faces_ = mesh.edge_faces;
  forward_.resize(ne), backward_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    forward_[e] = pack_directed_edge(mesh.edge_vertices[2 * e], mesh.edge_vertices[2 * e + 1]);
    backward_[e] = pack_directed_edge(mesh.edge_vertices[2 * e + 1], mesh.edge_vertices[2 * e]);
  }
}

std::size_t BruteForceSilhouette::extract(const float eye[3], std::uint64_t* out, ExtractionStats* stats) {
  const std::size_t nf = a_.size(), ne = forward_.size();
  const float x = eye[0], y = eye[1], z = eye[2];
  const float *a = a_.data(), *b = b_.data(), *c = c_.data(), *d = d_.data();
  std::uint8_t* front = front_.data();
  for (std::size_t f = 0; f < nf; ++f) front[f] = a[f] * x + b[f] * y + c[f] * z + d[f] > 0.0f;
  std::size_t count = 0;
  const std::uint32_t* faces = edge_faces_.data();
  for (std::size_t e = 0; e < ne; ++e) {
    const unsigned l = front[faces[2 * e]], r = front[faces[2 * e + 1]];
    // A silhouette edge is rare (a few per cent): branch, and read its vertices only then.
    if (l ^ r) out[count++] = l ? forward_[e] : backward_[e];
  }
  if (stats) {
    stats->silhouette_edges = count;
    stats->tested_edges = ne;
    stats->tested_nodes = 0;
  }
  return count;
}

std::size_t BruteForceSilhouette::extract_per_edge(const float eye[3], std::uint64_t* out) {
  if (edge_planes_.empty() && !forward_.empty()) {
    edge_planes_.resize(8 * forward_.size());
    for (std::size_t e = 0; e < forward_.size(); ++e)
      for (std::size_t side = 0; side < 2; ++side) {
        const std::size_t f = edge_faces_[2 * e + side];
        const float plane[4] = {a_[f], b_[f], c_[f], d_[f]};
        for (int k = 0; k < 4; ++k) edge_planes_[8 * e + 4 * side + k] = plane[k];
      }
  }
  std::size_t count = 0;
  const float* p = edge_planes_.data();
  for (std::size_t e = 0; e < forward_.size(); ++e) {
    const bool l = face_front(p + 8 * e, eye), r = face_front(p + 8 * e + 4, eye);
    if (l != r) out[count++] = l ? forward_[e] : backward_[e];
  }
  return count;
}

}  // namespace silclip
