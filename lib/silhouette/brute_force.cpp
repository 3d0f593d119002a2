// silclip — brute-force silhouette extraction (see brute_force.h).
#include "silhouette/brute_force.h"

#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace silclip {

BruteForceSilhouette::BruteForceSilhouette(const SilhouetteMesh& mesh) {
  const std::size_t nf = mesh.face_count(), ne = mesh.edge_count();
  blocks_.assign((nf + 3) / 4, PlaneBlock{});
  front_.resize(4 * blocks_.size());
  for (std::size_t f = 0; f < nf; ++f) {
    PlaneBlock& b = blocks_[f / 4];
    b.a[f % 4] = mesh.planes[4 * f], b.b[f % 4] = mesh.planes[4 * f + 1];
    b.c[f % 4] = mesh.planes[4 * f + 2], b.d[f % 4] = mesh.planes[4 * f + 3];
  }
  edge_faces_ = mesh.edge_faces;
  forward_.resize(ne), backward_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    forward_[e] = pack_directed_edge(mesh.edge_vertices[2 * e], mesh.edge_vertices[2 * e + 1]);
    backward_[e] = pack_directed_edge(mesh.edge_vertices[2 * e + 1], mesh.edge_vertices[2 * e]);
  }
}

std::size_t BruteForceSilhouette::extract(const float eye[3], std::uint64_t* out, ExtractionStats* stats) {
  const std::size_t nb = blocks_.size(), ne = forward_.size();
  std::uint8_t* front = front_.data();
#if defined(__SSE2__)
  const __m128 x = _mm_set1_ps(eye[0]), y = _mm_set1_ps(eye[1]), z = _mm_set1_ps(eye[2]), zero = _mm_setzero_ps();
  for (std::size_t i = 0; i < nb; ++i) {
    const PlaneBlock& p = blocks_[i];
    __m128 v = _mm_mul_ps(_mm_load_ps(p.a), x);
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p.b), y));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p.c), z));
    v = _mm_add_ps(v, _mm_load_ps(p.d));
    // Lane masks (0 or −1) narrowed to four bytes of 0 or 1.
    const __m128i m = _mm_castps_si128(_mm_cmpgt_ps(v, zero));
    const __m128i bytes = _mm_packs_epi16(_mm_packs_epi32(m, m), _mm_setzero_si128());
    const std::uint32_t w = static_cast<std::uint32_t>(_mm_cvtsi128_si32(bytes)) & 0x01010101u;
    std::memcpy(front + 4 * i, &w, 4);
  }
#else
  for (std::size_t i = 0; i < nb; ++i)
    for (int q = 0; q < 4; ++q) {
      const PlaneBlock& p = blocks_[i];
      const float plane[4] = {p.a[q], p.b[q], p.c[q], p.d[q]};
      front[4 * i + q] = face_front(plane, eye);
    }
#endif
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
        const PlaneBlock& b = blocks_[f / 4];
        const float plane[4] = {b.a[f % 4], b.b[f % 4], b.c[f % 4], b.d[f % 4]};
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
