// Tests of lib/bake/atlas_face_order (paper §4): the coarse faces along a 3D Hilbert curve, so
// that neighbours in the atlas are neighbours on the hull. Distances are measured between face
// centroids, the layout's adjacency from its cells, both independently of the order's code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include "bake/atlas_face_order.h"
#include "bake/atlas_layout.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"

using namespace silclip;

namespace {

double centroid_distance(const RawMesh& m, std::uint32_t a, std::uint32_t b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    double ca = 0, cb = 0;
    for (int j = 0; j < 3; ++j) {
      ca += m.positions[3 * m.triangles[3 * a + j] + k];
      cb += m.positions[3 * m.triangles[3 * b + j] + k];
    }
    d2 += (ca - cb) * (ca - cb) / 9.0;
  }
  return std::sqrt(d2);
}

// The sphere built-in's outer hull of 600 faces with its faces in a seeded random order, so that
// the faces' index order says nothing about where they are.
RawMesh shuffled_sphere_hull() {
  const RawMesh hull = outer_hull_mesh(make_icosphere(4), 600);
  std::vector<std::size_t> perm(hull.face_count());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::shuffle(perm.begin(), perm.end(), std::mt19937(11));
  RawMesh out = hull;
  for (std::size_t f = 0; f < perm.size(); ++f)
    for (int j = 0; j < 3; ++j) out.triangles[3 * f + j] = hull.triangles[3 * perm[f] + j];
  return out;
}

bool is_permutation_of_faces(const std::vector<std::uint32_t>& order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<int> seen(n, 0);
  for (const std::uint32_t f : order) {
    if (f >= n || seen[f]) return false;
    seen[f] = 1;
  }
  return true;
}

}  // namespace

// Every grid point once, consecutive indices 6-neighbours (one unit step along one axis).
TEST(AtlasFaceOrder, HilbertIndex3dIsAPermutationWithNeighbouringSteps) {
  for (int bits = 1; bits <= 4; ++bits) {
    const std::uint32_t side = 1u << bits;
    const std::size_t n = std::size_t{side} * side * side;
    std::vector<std::int64_t> point_of(n, -1);
    for (std::uint32_t z = 0; z < side; ++z)
      for (std::uint32_t y = 0; y < side; ++y)
        for (std::uint32_t x = 0; x < side; ++x) {
          const std::uint64_t key = hilbert_index_3d(x, y, z, bits);
          ASSERT_LT(key, n) << bits << " bits";
          EXPECT_EQ(point_of[key], -1) << "index " << key << " twice, " << bits << " bits";
          point_of[key] = (std::int64_t{z} * side + y) * side + x;
        }
    std::size_t bad = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const std::int64_t a = point_of[k - 1], b = point_of[k];
      const std::int64_t dx = std::abs(a % side - b % side), dy = std::abs(a / side % side - b / side % side),
                         dz = std::abs(a / side / side - b / side / side);
      bad += dx + dy + dz != 1;
    }
    EXPECT_EQ(bad, 0u) << bits << " bits";
  }
}

TEST(AtlasFaceOrder, APermutationDeterministicAndSafeOnDegenerateMeshes) {
  const RawMesh hull = shuffled_sphere_hull();
  const std::vector<std::uint32_t> order = atlas_face_order(hull);
  EXPECT_TRUE(is_permutation_of_faces(order, hull.face_count()));
  EXPECT_EQ(atlas_face_order(hull), order);
  EXPECT_TRUE(atlas_face_order(RawMesh{}).empty());
  // Every face at one point: all keys tie, so index order.
  RawMesh flat;
  flat.positions = {1, 2, 3};
  flat.triangles = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(atlas_face_order(flat), (std::vector<std::uint32_t>{0, 1, 2}));
  // A non-finite coordinate: still a permutation.
  RawMesh bad = hull;
  bad.positions[0] = std::nan("");
  bad.positions[4] = HUGE_VAL;
  EXPECT_TRUE(is_permutation_of_faces(atlas_face_order(bad), bad.face_count()));
}

// Consecutive slots hold faces close together on the hull: the mean centroid distance between
// the faces of slots s and s + 1 is far below that of the index order on the shuffled mesh.
TEST(AtlasFaceOrder, ConsecutiveSlotsAreCloseOnTheSphereHull) {
  const RawMesh hull = shuffled_sphere_hull();
  const std::vector<std::uint32_t> order = atlas_face_order(hull);
  double ordered = 0, plain = 0;
  for (std::size_t s = 1; s < order.size(); ++s) {
    ordered += centroid_distance(hull, order[s - 1], order[s]);
    plain += centroid_distance(hull, static_cast<std::uint32_t>(s - 1), static_cast<std::uint32_t>(s));
  }
  std::printf("consecutive slots: mean %.4f against %.4f\n", ordered / (order.size() - 1), plain / (order.size() - 1));
  EXPECT_LT(ordered, 0.2 * plain) << "mean " << ordered / (order.size() - 1) << " against " << plain / (order.size() - 1);
}

// In the atlas built with the order, the faces in 4-neighbouring cells (and the two halves of a
// cell) are close on the hull: what the coarse mip levels average is a neighbourhood. A third of
// the index order's mean (measured 0.33: cells next to each other in the image but far apart
// along the 2D curve hold faces far apart along the 3D one).
TEST(AtlasFaceOrder, NeighboursInTheAtlasAreNeighboursOnTheHull) {
  const RawMesh hull = shuffled_sphere_hull();
  const std::vector<std::uint32_t> order = atlas_face_order(hull);
  auto mean_neighbour_distance = [&hull](const AtlasLayout& a) {
    double sum = 0;
    std::size_t pairs = 0;
    auto at = [&a](int c, int r, int h) { return a.cell_faces[2 * (std::size_t(r) * a.columns + c) + h]; };
    for (int r = 0; r < a.rows; ++r)
      for (int c = 0; c < a.columns; ++c)
        for (int h = 0; h < 2; ++h) {
          const std::uint32_t f = at(c, r, h);
          if (f == kNoAtlasFace) continue;
          const std::uint32_t others[3] = {h == 0 ? at(c, r, 1) : kNoAtlasFace,
                                           c + 1 < a.columns ? at(c + 1, r, h) : kNoAtlasFace,
                                           r + 1 < a.rows ? at(c, r + 1, h) : kNoAtlasFace};
          for (const std::uint32_t g : others)
            if (g != kNoAtlasFace) sum += centroid_distance(hull, f, g), ++pairs;
        }
    return sum / static_cast<double>(pairs);
  };
  const double ordered = mean_neighbour_distance(build_atlas_layout(hull.face_count(), 128, kAutoGutter, &order));
  const double plain = mean_neighbour_distance(build_atlas_layout(hull.face_count(), 128));
  std::printf("atlas neighbours: mean %.4f against %.4f\n", ordered, plain);
  EXPECT_LT(ordered, 0.4 * plain) << "mean " << ordered << " against " << plain;
}
