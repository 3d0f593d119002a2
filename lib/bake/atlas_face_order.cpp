// silclip — atlas_face_order: the coarse faces along a 3D Hilbert curve (see atlas_face_order.h).
#include "bake/atlas_face_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace silclip {

std::uint64_t hilbert_index_3d(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  // The coordinates are turned, level by level from the coarsest, into the "transposed" index
  // (Skilling, "Programming the Hilbert curve", 2004): at each level the lower bits are
  // reflected or exchanged so that the sub-cube is traversed in the orientation the curve
  // enters it with, then the result is Gray-decoded. Bit j of axis i of the transposed form is
  // then bit 3j + (2 − i) of the index.
  std::uint32_t X[3] = {x, y, z};
  const std::uint32_t top = std::uint32_t{1} << (bits - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (X[i] & q) {
        X[0] ^= p;  // reflect the lower bits of axis 0
      } else {      // exchange the lower bits of axes 0 and i
        const std::uint32_t t = (X[0] ^ X[i]) & p;
        X[0] ^= t;
        X[i] ^= t;
      }
    }
  }
  for (int i = 1; i < 3; ++i) X[i] ^= X[i - 1];  // Gray encode
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (X[2] & q) t ^= q - 1;
  for (std::uint32_t& v : X) v ^= t;
  std::uint64_t key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i) key = (key << 1) | ((X[i] >> b) & 1u);
  return key;
}

std::vector<std::uint32_t> atlas_face_order(const RawMesh& mesh) {
  constexpr int kBits = 10;
  const std::size_t n = mesh.face_count();
  std::vector<double> centroid(3 * n);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) {
      double c = 0;
      for (int j = 0; j < 3; ++j) c += mesh.positions[3 * mesh.triangles[3 * f + j] + k];
      c /= 3.0;
      centroid[3 * f + k] = c;
      if (std::isfinite(c)) lo[k] = std::min(lo[k], c), hi[k] = std::max(hi[k], c);
    }
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.0});
  const double scale = side > 0 && std::isfinite(side) ? ((1 << kBits) - 1) / side : 0.0;
  std::vector<std::uint64_t> key(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    std::uint32_t q[3];
    for (int k = 0; k < 3; ++k) {
      const double c = centroid[3 * f + k];
      const double v = std::isfinite(c) ? (c - lo[k]) * scale : 0.0;
      q[k] = static_cast<std::uint32_t>(std::clamp(std::lround(v), 0L, static_cast<long>((1 << kBits) - 1)));
    }
    key[f] = hilbert_index_3d(q[0], q[1], q[2], kBits);
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&key](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  return order;
}

}  // namespace silclip
