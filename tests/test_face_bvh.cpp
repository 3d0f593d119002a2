// Tests of the face hierarchy (geom/face_bvh.h) and the point–triangle distance
// (geom/point_triangle.h): every query against brute force, on random and degenerate meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "geom/face_bvh.h"
#include "geom/point_triangle.h"

namespace {

using silclip::FaceBvh;
using silclip::FaceBvhOptions;

struct Soup {
  std::string name;
  std::vector<double> positions;
  std::vector<std::uint32_t> triangles;
  std::size_t faces() const { return triangles.size() / 3; }
  const double* p(std::uint32_t v) const { return &positions[3 * std::size_t{v}]; }
};

// Triangles of random size and place in the unit cube, then scaled and moved.
Soup random_soup(std::mt19937& rng, std::size_t faces, double scale, double offset) {
  std::uniform_real_distribution<double> u(0, 1), small(-0.08, 0.08);
  Soup s;
  for (std::size_t f = 0; f < faces; ++f) {
    const double c[3] = {u(rng), u(rng), u(rng)};
    const double size = f % 97 == 0 ? 6.0 : 1.0;  // now and then a large face
    for (int k = 0; k < 3; ++k) {
      s.triangles.push_back(static_cast<std::uint32_t>(s.positions.size() / 3));
      for (int j = 0; j < 3; ++j) s.positions.push_back((c[j] + size * small(rng)) * scale + offset);
    }
  }
  return s;
}

// The degenerate cases: coplanar faces (a grid in z = 0), slivers, duplicate faces, faces that
// collapse to a segment or a point, all on shared vertices.
Soup degenerate_soup(double scale, double offset) {
  Soup s;
  s.name = "degenerate";
  auto vertex = [&](double x, double y, double z) {
    for (double c : {x, y, z}) s.positions.push_back(c * scale + offset);
    return static_cast<std::uint32_t>(s.positions.size() / 3 - 1);
  };
  const int n = 12;
  std::vector<std::uint32_t> grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.push_back(vertex(i / double(n), j / double(n), 0));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = grid[j * (n + 1) + i], b = a + 1, c = a + n + 1, d = c + 1;
      s.triangles.insert(s.triangles.end(), {a, b, d, a, d, c});
      if ((i + j) % 5 == 0) s.triangles.insert(s.triangles.end(), {a, b, d});  // duplicate face
    }
  for (int k = 0; k < 40; ++k) {  // slivers: long, a hair wide, through the grid
    const double t = k / 40.0;
    const std::uint32_t a = vertex(-0.2, t, -0.1), b = vertex(1.2, t + 1e-9, 0.1), c = vertex(0.5, t + 2e-9, 1e-7 * k);
    s.triangles.insert(s.triangles.end(), {a, b, c});
    const std::uint32_t e = vertex(t, 0.3, 0.5), g = vertex(t, 0.6, 0.5), h = vertex(t, 0.9, 0.5);
    s.triangles.insert(s.triangles.end(), {e, g, h});  // collinear: a segment
    s.triangles.insert(s.triangles.end(), {e, e, e});  // a point
  }
  return s;
}

std::vector<Soup> soups() {
  std::mt19937 rng(12345);
  std::vector<Soup> out;
  for (const auto& [scale, offset, faces] : std::vector<std::tuple<double, double, std::size_t>>{
           {1, 0, 3}, {1, 0, 1000}, {1e-4, 0, 700}, {1e4, 0, 700}, {1, 1e6, 700}, {1e-4, 1e6, 300}}) {
    Soup s = random_soup(rng, faces, scale, offset);
    s.name = "random " + std::to_string(faces) + " faces, scale " + std::to_string(scale) + ", offset " +
             std::to_string(offset);
    out.push_back(std::move(s));
  }
  for (const auto& [scale, offset] : std::vector<std::pair<double, double>>{{1, 0}, {1e-4, 0}, {1e4, 0}, {1, 1e6}}) {
    Soup s = degenerate_soup(scale, offset);
    s.name += " scale " + std::to_string(scale) + " offset " + std::to_string(offset);
    out.push_back(std::move(s));
  }
  return out;
}

void face_box(const Soup& s, std::size_t f, double* b) {
  for (int k = 0; k < 3; ++k) {
    b[k] = std::numeric_limits<double>::infinity();
    b[3 + k] = -std::numeric_limits<double>::infinity();
  }
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) {
      b[k] = std::min(b[k], s.p(s.triangles[3 * f + c])[k]);
      b[3 + k] = std::max(b[3 + k], s.p(s.triangles[3 * f + c])[k]);
    }
}

// body(s) for every soup of soups(), traced by its name.
template <class Body>
void for_each_soup(Body&& body) {
  for (const Soup& s : soups()) {
    SCOPED_TRACE(s.name);
    body(s);
  }
}

// Every face's box, six doubles a face (face_box).
std::vector<double> face_boxes(const Soup& s) {
  std::vector<double> boxes(6 * s.faces());
  for (std::size_t f = 0; f < s.faces(); ++f) face_box(s, f, &boxes[6 * f]);
  return boxes;
}

// The tree (FaceBvh or FaceBvhF) over the soup, with the default options.
template <class Tree>
Tree tree_of(const Soup& s) {
  Tree tree;
  tree.build(s.positions.data(), s.triangles.data(), s.faces());
  return tree;
}

bool boxes_meet(const double* b, const double* lo, const double* hi) {
  for (int k = 0; k < 3; ++k)
    if (b[k] > hi[k] || lo[k] > b[3 + k]) return false;
  return true;
}

// The segment a + t (b - a), t in [t0, t1], meets the box padded by pad: clipped per axis.
bool segment_meets(const double* box, const double* a, const double* d, double t0, double t1, double pad) {
  for (int k = 0; k < 3; ++k) {
    const double l = box[k] - pad, h = box[3 + k] + pad;
    if (d[k] == 0) {
      if (a[k] < l || a[k] > h) return false;
      continue;
    }
    const double x = (l - a[k]) / d[k], y = (h - a[k]) / d[k];
    t0 = std::max(t0, std::min(x, y));
    t1 = std::min(t1, std::max(x, y));
    if (t0 > t1) return false;
  }
  return true;
}

std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// A query point near the soup: a corner, a point on a face, or somewhere in its box.
void query_point(const Soup& s, std::mt19937& rng, double* q) {
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t f = rng() % s.faces();
  const double* a = s.p(s.triangles[3 * f]);
  const double* b = s.p(s.triangles[3 * f + 1]);
  const double* c = s.p(s.triangles[3 * f + 2]);
  const int kind = static_cast<int>(rng() % 3);
  const double x = u(rng), y = u(rng) * (1 - x);
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = INFINITY, hi[k] = -INFINITY;
  for (std::size_t i = 0; i < s.positions.size(); ++i)
    lo[i % 3] = std::min(lo[i % 3], s.positions[i]), hi[i % 3] = std::max(hi[i % 3], s.positions[i]);
  for (int k = 0; k < 3; ++k) {
    if (kind == 0) q[k] = a[k];
    if (kind == 1) q[k] = a[k] + x * (b[k] - a[k]) + y * (c[k] - a[k]);
    if (kind == 2) q[k] = lo[k] + (hi[k] - lo[k]) * (1.4 * u(rng) - 0.2);
  }
}

TEST(FaceBvh, NodeCountAndLayout) {
  for (std::uint32_t leaf : {1u, 4u, 8u})
    for (std::uint32_t n : {1u, 2u, 3u, 4u, 5u, 8u, 9u, 17u, 100u, 1000u, 4097u}) {
      std::function<std::uint32_t(std::uint32_t)> count = [&](std::uint32_t m) -> std::uint32_t {
        return m <= leaf ? 1 : 1 + count(m / 2) + count(m - m / 2);
      };
      EXPECT_EQ(FaceBvh::nodes_for(n, leaf), count(n)) << n << " faces, leaves of " << leaf;
    }
  EXPECT_EQ(FaceBvh::nodes_for(0, 4), 0u);
}

TEST(FaceBvh, EveryFaceInOneLeafAndBoxesNest) {
  for_each_soup([&](const Soup& s) {
    for (std::uint32_t leaf : {1u, 4u, 8u}) {
      FaceBvhOptions options;
      options.leaf_size = leaf;
      FaceBvh tree;
      tree.build(s.positions.data(), s.triangles.data(), s.faces(), options);
      ASSERT_EQ(tree.size(), s.faces());
      ASSERT_EQ(tree.node_count(), FaceBvh::nodes_for(static_cast<std::uint32_t>(s.faces()), leaf));
      std::vector<int> seen(s.faces(), 0);
      std::size_t opened = 0;
      tree.traverse(
          [&](std::uint32_t i) {
            ++opened;
            const FaceBvh::Node& n = tree.node(i);
            if (!n.leaf()) {  // depth-first: the first child follows, both inside their parent
              EXPECT_GT(n.first, i + 1);
              for (std::uint32_t c : {i + 1, n.first})
                for (int k = 0; k < 3; ++k) {
                  EXPECT_LE(n.lo()[k], tree.node(c).lo()[k]);
                  EXPECT_GE(n.hi()[k], tree.node(c).hi()[k]);
                }
            }
            return true;
          },
          [&](std::uint32_t i) {
            const FaceBvh::Node& n = tree.node(i);
            EXPECT_LE(n.count, leaf);
            for (std::uint32_t slot = n.first; slot < n.first + n.count; ++slot) {
              const std::uint32_t f = tree.face_at(slot);
              ++seen[f];
              double b[6];
              face_box(s, f, b);
              for (int k = 0; k < 6; ++k) EXPECT_EQ(tree.box_at(slot)[k], b[k]);  // exact
              for (int k = 0; k < 3; ++k) {
                EXPECT_LE(n.lo()[k], b[k]);
                EXPECT_GE(n.hi()[k], b[3 + k]);
              }
            }
          });
      EXPECT_EQ(opened, tree.node_count());
      for (std::size_t f = 0; f < s.faces(); ++f) ASSERT_EQ(seen[f], 1) << "face " << f;
    }
  });
}

TEST(FaceBvh, BoxQueryMatchesBruteForce) {
  std::mt19937 rng(7);
  for_each_soup([&](const Soup& s) {
    FaceBvh tree = tree_of<FaceBvh>(s);
    const std::vector<double> boxes = face_boxes(s);
    for (int trial = 0; trial < 300; ++trial) {
      double a[3], b[3], lo[3], hi[3];
      query_point(s, rng, a);
      query_point(s, rng, b);
      const bool point = trial % 3 == 0;  // a point query: lo == hi, also exactly at corners
      for (int k = 0; k < 3; ++k) {
        lo[k] = point ? a[k] : std::min(a[k], b[k]);
        hi[k] = point ? a[k] : std::max(a[k], b[k]);
      }
      std::vector<std::uint32_t> expected, got;
      for (std::size_t f = 0; f < s.faces(); ++f)
        if (boxes_meet(&boxes[6 * f], lo, hi)) expected.push_back(static_cast<std::uint32_t>(f));
      EXPECT_TRUE(tree.query_box(lo, hi, [&](std::uint32_t f) { got.push_back(f); }));
      ASSERT_EQ(sorted(got), expected) << "trial " << trial;
    }
  });
}

// The float tree's boxes are rounded outward: its box query finds every face the exact one
// finds, and only faces whose exact box is within float rounding of the query box.
TEST(FaceBvh, FloatBoxesAreAConservativeFilter) {
  std::mt19937 rng(31);
  for_each_soup([&](const Soup& s) {
    FaceBvh exact = tree_of<FaceBvh>(s);
    silclip::FaceBvhF rounded = tree_of<silclip::FaceBvhF>(s);
    for (int trial = 0; trial < 200; ++trial) {
      double a[3], b[3], lo[3], hi[3];
      query_point(s, rng, a);
      query_point(s, rng, b);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(a[k], b[k]), hi[k] = std::max(a[k], b[k]);
      float q[6];
      silclip::FaceBvhF::stored_box(lo, hi, q);
      std::vector<std::uint32_t> want, got;
      exact.query_box(lo, hi, [&](std::uint32_t f) { want.push_back(f); });
      rounded.query_box(q, q + 3, [&](std::uint32_t f, const float* box) {
        double fb[6];
        face_box(s, f, fb);
        for (int k = 0; k < 3; ++k) {
          EXPECT_LE(box[k], fb[k]);
          EXPECT_GE(box[3 + k], fb[3 + k]);
          // Within float rounding of the query box.
          const double ulp = 2 * std::ldexp(1.0, std::ilogb(std::max({std::fabs(lo[k]), std::fabs(hi[k]), 1e-30})) - 23);
          EXPECT_LE(fb[k], hi[k] + 2 * ulp);
          EXPECT_GE(fb[3 + k], lo[k] - 2 * ulp);
        }
        got.push_back(f);
      });
      got = sorted(got);
      want = sorted(want);
      ASSERT_TRUE(std::includes(got.begin(), got.end(), want.begin(), want.end())) << "trial " << trial;
    }
  });
}

TEST(FaceBvh, QueriesStopWhenTheVisitorSaysSo) {
  std::mt19937 rng(3);
  const Soup s = random_soup(rng, 500, 1, 0);
  FaceBvh tree = tree_of<FaceBvh>(s);
  const double lo[3] = {-1, -1, -1}, hi[3] = {2, 2, 2};
  int visits = 0;
  EXPECT_FALSE(tree.query_box(lo, hi, [&](std::uint32_t) { return ++visits < 10; }));
  EXPECT_EQ(visits, 10);
  visits = 0;
  const double a[3] = {-1, -1, -1}, b[3] = {2, 2, 2};
  EXPECT_FALSE(tree.query_segment(a, b, 10.0, [&](std::uint32_t) { return ++visits < 2; }));
  EXPECT_EQ(visits, 2);
}

TEST(FaceBvh, SegmentAndRayQueriesMatchBruteForce) {
  std::mt19937 rng(11);
  for_each_soup([&](const Soup& s) {
    FaceBvh tree = tree_of<FaceBvh>(s);
    const std::vector<double> boxes = face_boxes(s);
    for (int trial = 0; trial < 300; ++trial) {
      double a[3], b[3];
      query_point(s, rng, a);
      query_point(s, rng, b);
      if (trial % 4 == 0) b[trial % 3] = a[trial % 3];  // parallel to a coordinate plane
      if (trial % 7 == 0) std::copy(a, a + 3, b);       // a point
      const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double pad = trial % 2 ? 0.0 : 1e-3 * std::fabs(a[0] - b[0]);
      std::vector<std::uint32_t> expected, got, expected_ray, got_ray;
      for (std::size_t f = 0; f < s.faces(); ++f) {
        if (segment_meets(&boxes[6 * f], a, d, 0, 1, pad)) expected.push_back(static_cast<std::uint32_t>(f));
        if (segment_meets(&boxes[6 * f], a, d, 0, INFINITY, pad)) expected_ray.push_back(static_cast<std::uint32_t>(f));
      }
      tree.query_segment(a, b, pad, [&](std::uint32_t f) { got.push_back(f); });
      tree.query_ray(a, d, 0, INFINITY, pad, [&](std::uint32_t f) { got_ray.push_back(f); });
      ASSERT_EQ(sorted(got), expected) << "trial " << trial;
      ASSERT_EQ(sorted(got_ray), expected_ray) << "trial " << trial;
    }
  });
}

TEST(FaceBvh, SegmentThroughAFaceFindsIt) {
  std::mt19937 rng(5);
  for_each_soup([&](const Soup& s) {
    FaceBvh tree = tree_of<FaceBvh>(s);
    std::uniform_real_distribution<double> u(0, 1);
    for (int trial = 0; trial < 200; ++trial) {
      const std::uint32_t f = static_cast<std::uint32_t>(rng() % s.faces());
      const double *A = s.p(s.triangles[3 * f]), *B = s.p(s.triangles[3 * f + 1]), *C = s.p(s.triangles[3 * f + 2]);
      const double x = u(rng), y = u(rng) * (1 - x);
      double on[3], a[3], b[3], far[3];
      query_point(s, rng, far);
      for (int k = 0; k < 3; ++k) {
        on[k] = A[k] + x * (B[k] - A[k]) + y * (C[k] - A[k]);
        a[k] = on[k] - (far[k] - on[k]);
        b[k] = far[k];
      }
      bool found = false;
      const double pad = 1e-9 * (1 + std::fabs(on[0]) + std::fabs(on[1]) + std::fabs(on[2]));
      tree.query_segment(a, b, pad, [&](std::uint32_t g) { found = found || g == f; });
      ASSERT_TRUE(found) << "face " << f << " trial " << trial;
    }
  });
}

TEST(FaceBvh, ClosestPointMatchesBruteForce) {
  std::mt19937 rng(13);
  for_each_soup([&](const Soup& s) {
    FaceBvh tree = tree_of<FaceBvh>(s);
    for (int trial = 0; trial < 200; ++trial) {
      double q[3];
      query_point(s, rng, q);
      double best = INFINITY;
      for (std::size_t f = 0; f < s.faces(); ++f)
        best = std::min(best, silclip::point_triangle_distance2(s.p(s.triangles[3 * f]), s.p(s.triangles[3 * f + 1]),
                                                                s.p(s.triangles[3 * f + 2]), q));
      const FaceBvh::Closest c = tree.closest(q, s.positions.data(), s.triangles.data());
      ASSERT_LT(c.face, s.faces());
      EXPECT_EQ(c.distance2, best) << "trial " << trial;
      const double* A = s.p(s.triangles[3 * c.face]);
      const double* B = s.p(s.triangles[3 * c.face + 1]);
      const double* C = s.p(s.triangles[3 * c.face + 2]);
      double u, v;
      EXPECT_EQ(silclip::point_triangle_distance2(A, B, C, q, &u, &v), c.distance2);
      EXPECT_EQ(u, c.u);
      EXPECT_EQ(v, c.v);
      EXPECT_GE(u, 0);
      EXPECT_GE(v, 0);
      EXPECT_LE(u + v, 1);
      // Within a limit below the answer: none.
      if (best > 0) {
        const FaceBvh::Closest none = tree.closest(q, s.positions.data(), s.triangles.data(), 0.5 * best);
        EXPECT_EQ(none.face, std::numeric_limits<std::uint32_t>::max());
      }
    }
  });
}

TEST(FaceBvh, RefitAfterMovingVerticesMatchesBruteForce) {
  std::mt19937 rng(17);
  for (Soup s : soups()) {
    SCOPED_TRACE(s.name);
    // Build over a subset of the faces with ids, as the hull builder does with its live faces.
    std::vector<std::uint32_t> ids;
    std::vector<double> boxes;
    for (std::size_t f = 0; f < s.faces(); ++f) {
      if (f % 5 == 3) continue;
      ids.push_back(static_cast<std::uint32_t>(f));
      double b[6];
      face_box(s, f, b);
      boxes.insert(boxes.end(), b, b + 6);
    }
    FaceBvhOptions options;
    options.refit = true;
    FaceBvh tree;
    tree.build_boxes(boxes.data(), ids.size(), ids.data(), options);
    std::vector<std::uint8_t> indexed(s.faces(), 0), removed(s.faces(), 0);
    for (std::uint32_t f : ids) indexed[f] = 1;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i < s.positions.size(); ++i)
      lo[i % 3] = std::min(lo[i % 3], s.positions[i]), hi[i % 3] = std::max(hi[i % 3], s.positions[i]);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (int round = 0; round < 20; ++round) {
      // Move a few vertices (far, sometimes), refit every face that uses them; remove some.
      for (int m = 0; m < 10; ++m) {
        const std::uint32_t v = static_cast<std::uint32_t>(rng() % (s.positions.size() / 3));
        for (int k = 0; k < 3; ++k) s.positions[3 * v + k] += u(rng) * (hi[k] - lo[k]);
        for (std::size_t f = 0; f < s.faces(); ++f)
          if (!removed[f] && (s.triangles[3 * f] == v || s.triangles[3 * f + 1] == v || s.triangles[3 * f + 2] == v)) {
            double b[6];
            face_box(s, f, b);
            tree.refit(static_cast<std::uint32_t>(f), b, b + 3);
          }
      }
      const std::uint32_t gone = static_cast<std::uint32_t>(rng() % s.faces());
      tree.remove(gone);
      removed[gone] = 1;
      for (int trial = 0; trial < 20; ++trial) {
        double a[3], b[3], qlo[3], qhi[3];
        query_point(s, rng, a);
        query_point(s, rng, b);
        for (int k = 0; k < 3; ++k) qlo[k] = std::min(a[k], b[k]), qhi[k] = std::max(a[k], b[k]);
        std::vector<std::uint32_t> expected, got, expected_segment, got_segment;
        const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        for (std::size_t f = 0; f < s.faces(); ++f) {
          if (!indexed[f] || removed[f]) continue;
          double fb[6];
          face_box(s, f, fb);
          if (boxes_meet(fb, qlo, qhi)) expected.push_back(static_cast<std::uint32_t>(f));
          if (segment_meets(fb, a, d, 0, 1, 0)) expected_segment.push_back(static_cast<std::uint32_t>(f));
        }
        tree.query_box(qlo, qhi, [&](std::uint32_t f) { got.push_back(f); });
        tree.query_segment(a, b, 0.0, [&](std::uint32_t f) { got_segment.push_back(f); });
        ASSERT_EQ(sorted(got), expected) << "round " << round << " trial " << trial;
        ASSERT_EQ(sorted(got_segment), expected_segment) << "round " << round << " trial " << trial;
      }
    }
    // A face that was never indexed is ignored by refit.
    const double b[6] = {-1e300, -1e300, -1e300, 1e300, 1e300, 1e300};
    tree.refit(3, b, b + 3);
    const double q[3] = {1e299, 1e299, 1e299};
    tree.query_box(q, q, [&](std::uint32_t f) { EXPECT_NE(f, 3u); });
  }
}

TEST(FaceBvh, ParallelBuildIsTheSequentialOne) {
  std::mt19937 rng(19);
  const Soup s = random_soup(rng, 60000, 1, 0);  // enough faces for several build workers
  FaceBvh one, all;
  FaceBvhOptions options;
  options.threads = 1;
  one.build(s.positions.data(), s.triangles.data(), s.faces(), options);
  options.threads = 0;
  all.build(s.positions.data(), s.triangles.data(), s.faces(), options);
  ASSERT_EQ(one.node_count(), all.node_count());
  for (std::uint32_t i = 0; i < one.node_count(); ++i) {
    ASSERT_EQ(one.node(i).first, all.node(i).first) << i;
    ASSERT_EQ(one.node(i).count, all.node(i).count) << i;
    for (int k = 0; k < 6; ++k) ASSERT_EQ(one.node(i).box[k], all.node(i).box[k]) << i;
  }
  for (std::uint32_t slot = 0; slot < one.size(); ++slot) ASSERT_EQ(one.face_at(slot), all.face_at(slot));
}

TEST(FaceBvh, BuildIsCancelled) {
  std::mt19937 rng(23);
  const Soup s = random_soup(rng, 40000, 1, 0);
  silclip::CancelFlag cancel{true};
  FaceBvhOptions options;
  options.cancel = &cancel;
  FaceBvh tree;
  EXPECT_THROW(tree.build(s.positions.data(), s.triangles.data(), s.faces(), options), silclip::Cancelled);
}

TEST(FaceBvh, EmptyMesh) {
  FaceBvh tree;
  tree.build(nullptr, nullptr, 0);
  EXPECT_TRUE(tree.empty());
  const double q[3] = {0, 0, 0};
  EXPECT_TRUE(tree.query_box(q, q, [](std::uint32_t) { ADD_FAILURE(); }));
  EXPECT_TRUE(tree.query_segment(q, q, 0.0, [](std::uint32_t) { ADD_FAILURE(); }));
  EXPECT_EQ(tree.closest(q, nullptr, nullptr).face, std::numeric_limits<std::uint32_t>::max());
}

// The distance against a dense sampling of the triangle: never above any sample, and not
// far below the best one (the sampling's own resolution), degenerate triangles included.
TEST(PointTriangle, DistanceAgainstSampling) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<std::array<double, 9>> triangles = {
      {0, 0, 0, 1, 0, 0, 0, 1, 0},              // proper
      {0, 0, 0, 1, 0, 0, 0.5, 1e-9, 0},         // sliver
      {0, 0, 0, 1, 1, 1, 2, 2, 2},              // collinear
      {0, 0, 0, 1, 1, 1, 0, 0, 0},              // two corners the same
      {0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3},  // a point
  };
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (double scale : {1e-4, 1.0, 1e4}) {
      double A[3], B[3], C[3];
      for (int k = 0; k < 3; ++k) {
        A[k] = triangles[t][k] * scale + 1e3 * scale;
        B[k] = triangles[t][3 + k] * scale + 1e3 * scale;
        C[k] = triangles[t][6 + k] * scale + 1e3 * scale;
      }
      for (int trial = 0; trial < 50; ++trial) {
        double q[3];
        for (int k = 0; k < 3; ++k) q[k] = A[k] + 1.5 * scale * u(rng);
        double uu, vv;
        const double d2 = silclip::point_triangle_distance2(A, B, C, q, &uu, &vv);
        EXPECT_GE(uu, 0);
        EXPECT_GE(vv, 0);
        EXPECT_LE(uu + vv, 1);
        double best = INFINITY;
        const int n = 200;
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j) {
            double e = 0;
            for (int k = 0; k < 3; ++k) {
              const double x = A[k] + (i / double(n)) * (B[k] - A[k]) + (j / double(n)) * (C[k] - A[k]) - q[k];
              e += x * x;
            }
            best = std::min(best, e);
          }
        const double tol = 1e-9 * scale * scale;
        EXPECT_LE(d2, best + tol) << "triangle " << t << " scale " << scale;
        EXPECT_GE(std::sqrt(d2), std::sqrt(best) - 2.0 * 1.8 * scale / n) << "triangle " << t;
      }
    }
}

}  // namespace
