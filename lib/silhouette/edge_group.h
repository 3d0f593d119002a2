// silclip — one group of four edges of the forest's stream (flat_forest.h), classified against
// the eye and written out: the inner step both traversals share (silhouette_extraction.cpp, the
// whole silhouette; frustum_culling.cpp, the part in the view frustum), so that both classify
// every edge as the brute force does, bit for bit.
#pragma once
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "silhouette/flat_forest.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {
namespace edge_group {

// Bit q set: lane q's face is front-facing, by face_front()'s operations in its order
// (((a·x + b·y) + c·z) + d > 0, no FMA: the build has -ffp-contract=off), so each lane agrees
// bit for bit with the brute force.
struct GroupFacing {
  unsigned left, right;
};

inline GroupFacing classify_group(const StreamEdgeGroup& g, const float eye[3]) {
#if defined(__SSE2__)
  const __m128 x = _mm_set1_ps(eye[0]), y = _mm_set1_ps(eye[1]), z = _mm_set1_ps(eye[2]), zero = _mm_setzero_ps();
  auto facing = [&](const float (*p)[4]) {
    __m128 v = _mm_mul_ps(_mm_load_ps(p[0]), x);
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p[1]), y));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_load_ps(p[2]), z));
    v = _mm_add_ps(v, _mm_load_ps(p[3]));
    return static_cast<unsigned>(_mm_movemask_ps(_mm_cmpgt_ps(v, zero)));
  };
  return {facing(g.left), facing(g.right)};
#else
  GroupFacing f{0, 0};
  for (unsigned q = 0; q < kGroupLanes; ++q) {
    const float l[4] = {g.left[0][q], g.left[1][q], g.left[2][q], g.left[3][q]};
    const float r[4] = {g.right[0][q], g.right[1][q], g.right[2][q], g.right[3][q]};
    f.left |= static_cast<unsigned>(face_front(l, eye)) << q;
    f.right |= static_cast<unsigned>(face_front(r, eye)) << q;
  }
  return f;
#endif
}

// Writes the group's four directed edges at out[count…], advancing count past the silhouette
// ones: lane q's pair (v[2q], v[2q+1]) is (source, target) when its left face is the front one
// (bit q of `left`), swapped otherwise; every lane is written, only silhouette lanes are kept.
// No branch on the (unpredictable) classification.
inline void emit_group(const std::uint32_t* v, unsigned left, unsigned silhouette, std::uint64_t* out,
                       std::size_t& count) {
#if defined(__SSE2__)
  // Two lanes at a time: the pairs as loaded are the packed edges (source in the low word, as
  // pack_directed_edge puts it on little-endian x86), their word-swapped copy the reversed ones.
  alignas(16) static const std::uint32_t keep[4][4] = {
      {0, 0, 0, 0}, {~0u, ~0u, 0, 0}, {0, 0, ~0u, ~0u}, {~0u, ~0u, ~0u, ~0u}};
  for (unsigned h = 0; h < 2; ++h) {
    const __m128i pairs = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + 4 * h));
    const __m128i swapped = _mm_shuffle_epi32(pairs, _MM_SHUFFLE(2, 3, 0, 1));
    const __m128i m = _mm_load_si128(reinterpret_cast<const __m128i*>(keep[(left >> (2 * h)) & 3u]));
    const __m128i e = _mm_or_si128(_mm_and_si128(m, pairs), _mm_andnot_si128(m, swapped));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + count), e);
    count += (silhouette >> (2 * h)) & 1u;
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + count), _mm_unpackhi_epi64(e, e));
    count += (silhouette >> (2 * h + 1)) & 1u;
  }
#else
  for (unsigned q = 0; q < kGroupLanes; ++q) {
    const unsigned l = (left >> q) & 1u;
    out[count] = pack_directed_edge(v[2 * q + 1 - l], v[2 * q + l]);
    count += (silhouette >> q) & 1u;
  }
#endif
}

}  // namespace edge_group
}  // namespace silclip
