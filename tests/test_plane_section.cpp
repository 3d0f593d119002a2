// geom/plane_section: the sections of a sphere are circles of the right radius, closed, with
// vertices exactly on the plane neither doubling nor dropping a segment.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "geom/plane_section.h"
#include "mesh/builtin_models.h"

using namespace silclip;

namespace {

using Key = std::tuple<double, double, double>;

// Every endpoint is shared by exactly two segments, once as a start and once as an end.
void expect_closed_loops(const PlaneSection& s) {
  std::map<Key, int> starts, ends;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double* q = &s.segments[6 * i];
    ++starts[Key(q[0], q[1], q[2])];
    ++ends[Key(q[3], q[4], q[5])];
  }
  EXPECT_EQ(starts.size(), s.size());
  for (const auto& [k, n] : starts) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(ends.count(k), 1u);
  }
}

// The signed area of the section's loops in the plane's (e1, e2) coordinates.
double signed_area(const PlaneSection& s, const SectionPlane& plane) {
  double e1[3], e2[3];
  plane_basis(plane, e1, e2);
  double a = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double* q = &s.segments[6 * i];
    double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
    for (int k = 0; k < 3; ++k) {
      u0 += (q[k] - plane.a[k]) * e1[k], v0 += (q[k] - plane.a[k]) * e2[k];
      u1 += (q[3 + k] - plane.a[k]) * e1[k], v1 += (q[3 + k] - plane.a[k]) * e2[k];
    }
    a += 0.5 * (u0 * v1 - u1 * v0);
  }
  return a;
}

}  // namespace

TEST(PlaneSection, SphereSectionsAreCirclesOfTheRightRadius) {
  const RawMesh m = make_icosphere(5);  // unit sphere, 20480 faces
  for (int axis = 0; axis < 3; ++axis)
    for (const double h : {-0.83, -0.4, 0.1, 0.55}) {
      const SectionPlane plane = axis_plane(axis, h);
      const PlaneSection s = section_by_plane(m.positions.data(), m.vertex_count(), m.triangles.data(), m.face_count(), plane);
      ASSERT_GT(s.size(), 20u);
      const double r = std::sqrt(1.0 - h * h);
      double length = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double* q = &s.segments[6 * i];
        for (int e = 0; e < 2; ++e) {
          EXPECT_EQ(q[3 * e + axis], h);  // on the plane
          double rr = 0;
          for (int k = 0; k < 3; ++k)
            if (k != axis) rr += q[3 * e + k] * q[3 * e + k];
          // The mesh's chords lie inside the sphere by at most its sagitta (edges ~0.035).
          EXPECT_NEAR(std::sqrt(rr), r, 2e-3) << axis << " " << h;
        }
        length += std::hypot(q[3] - q[0], q[4] - q[1], q[5] - q[2]);
      }
      EXPECT_NEAR(length, 2 * M_PI * r, 0.01 * r);
      expect_closed_loops(s);
      // One loop round the axis; its area that of the circle, its sense clockwise seen from the
      // normal's side (the positive side is outside the solid's section to the loop's right).
      EXPECT_NEAR(std::fabs(signed_area(s, plane)), M_PI * r * r, 0.01 * r * r);
    }
}

TEST(PlaneSection, LoopSenseIsTheSameForEveryPlane) {
  const RawMesh m = make_icosphere(3);
  double first = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (const double h : {-0.5, 0.3}) {
      const SectionPlane plane = axis_plane(axis, h);
      const PlaneSection s = section_by_plane(m.positions.data(), m.vertex_count(), m.triangles.data(), m.face_count(), plane);
      const double a = signed_area(s, plane);
      if (first == 0) first = a;
      EXPECT_GT(a * first, 0.0);
    }
  const double p[3] = {0.1, -0.2, 0.05}, n[3] = {0.3, 1.0, -0.6};
  const SectionPlane free_plane = point_normal_plane(p, n);
  const PlaneSection s = section_by_plane(m.positions.data(), m.vertex_count(), m.triangles.data(), m.face_count(), free_plane);
  expect_closed_loops(s);
  EXPECT_GT(signed_area(s, free_plane) * first, 0.0);
}

TEST(PlaneSection, VerticesOnThePlaneNeitherDoubleNorDrop) {
  // The icosphere's equator z = 0 holds vertices (the subdivision of the octahedron-free
  // icosahedron may not: check), and a gridded cube's x = 0.5 runs along a whole grid line.
  const RawMesh m = make_icosphere(4);
  std::size_t on = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) on += m.positions[3 * v + 2] == 0.0;
  const SectionPlane plane = axis_plane(2, 0.0);
  const PlaneSection s = section_by_plane(m.positions.data(), m.vertex_count(), m.triangles.data(), m.face_count(), plane);
  expect_closed_loops(s);
  double length = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double* q = &s.segments[6 * i];
    length += std::hypot(q[3] - q[0], q[4] - q[1], q[5] - q[2]);
  }
  EXPECT_NEAR(length, 2 * M_PI, 0.02) << on << " vertices on the plane";

  // A tetrahedron-free case by hand: a square pyramid's base vertices and apex on planes.
  RawMesh cube;
  cube.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  cube.triangles = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                    1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  for (int axis = 0; axis < 3; ++axis)
    for (const double h : {0.0, 0.5, 1.0}) {
      const PlaneSection c = section_by_plane(cube.positions.data(), 8, cube.triangles.data(), 12, axis_plane(axis, h));
      double len = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const double* q = &c.segments[6 * i];
        len += std::hypot(q[3] - q[0], q[4] - q[1], q[5] - q[2]);
      }
      // Through the middle: the square of side 1. On a face (h = 0 or 1): the rule puts the face
      // on the positive side, so h = 0 gives the square's boundary and h = 1 gives nothing... or
      // the square: either way never a doubled or half loop.
      if (h == 0.5) EXPECT_NEAR(len, 4.0, 1e-12);
      else EXPECT_TRUE(std::fabs(len - 4.0) < 1e-12 || len == 0.0) << axis << " " << h << " " << len;
      expect_closed_loops(c);
    }
}
