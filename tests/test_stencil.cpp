// Tests of lib/stencil (paper §6): contours joined from the directed silhouette edges, loop
// decomposition, fans about the centroid, and the CPU winding-number reference of the stencil
// pass, checked on hand-made loops, on the real silhouettes of a sphere and of the knot, and
// against analytic coverage (ray–sphere, ray–triangle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "mesh/builtin_models.h"
#include "silhouette/brute_force.h"
#include "silhouette/random_views.h"
#include "silhouette/silhouette_mesh.h"
#include "stencil/contours.h"
#include "stencil/fans.h"
#include "stencil/loop_decomposition.h"
#include "stencil/winding_raster.h"

using namespace silclip;

namespace {

using Edges = std::vector<std::uint64_t>;

Edges loop_edges(const std::vector<std::uint32_t>& loop) {
  Edges e;
  for (std::size_t i = 0; i < loop.size(); ++i) e.push_back(pack_directed_edge(loop[i], loop[(i + 1) % loop.size()]));
  return e;
}

Edges contour_edges(const Contours& c) {
  Edges e;
  for (std::size_t k = 0; k < c.loops(); ++k)
    for (std::uint32_t i = c.loop_start[k]; i < c.loop_start[k + 1]; ++i) {
      const std::uint32_t j = (i + 1 == c.loop_start[k + 1]) ? c.loop_start[k] : i + 1;
      e.push_back(pack_directed_edge(c.vertices[i], c.vertices[j]));
    }
  return e;
}

// Well-formed loops, each vertex-simple, using exactly the input's edges (as a multiset).
void expect_contours_of(const Edges& input, const Contours& c) {
  ASSERT_FALSE(c.loop_start.empty());
  EXPECT_EQ(c.loop_start.front(), 0u);
  EXPECT_EQ(c.loop_start.back(), c.vertices.size());
  EXPECT_EQ(c.edge_count(), c.vertices.size());
  for (std::size_t k = 0; k < c.loops(); ++k) {
    ASSERT_LT(c.loop_start[k], c.loop_start[k + 1]) << "empty loop " << k;
    std::vector<std::uint32_t> v(c.vertices.begin() + c.loop_start[k], c.vertices.begin() + c.loop_start[k + 1]);
    std::sort(v.begin(), v.end());
    EXPECT_EQ(std::adjacent_find(v.begin(), v.end()), v.end()) << "loop " << k << " visits a vertex twice";
  }
  Edges a = input, b = contour_edges(c);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b) << "the loops do not use every input edge exactly once";
}

// --- the real silhouettes --------------------------------------------------------------------

struct Model {
  RawMesh raw;
  SilhouetteMesh mesh;
  BruteForceSilhouette brute;
  explicit Model(RawMesh r) : raw(std::move(r)), mesh(make_silhouette_mesh(raw)), brute(mesh) {}
  Edges silhouette(const double eye[3]) {
    float e[3];
    eye_to_local(mesh, eye, e);
    Edges out(mesh.edge_count());
    out.resize(brute.extract(e, out.data()));
    return out;
  }
};

Model& sphere_model() {
  static Model m(make_icosphere(4));
  return m;
}
Model& knot_model() {
  static Model m(make_builtin_model("builtin:knot"));
  return m;
}

// Look-at the model's centre from `eye`, vertical fov 40°, square image, for coordinates relative
// to the centre (the fans' origin). Column-major floats, as glUniformMatrix4fv takes them.
struct Camera {
  glm::dmat4 mvp;
  float mvp_f[16];
  glm::dvec3 eye_rel;  // the eye relative to the centre
};
Camera look_at_centre(const SilhouetteMesh& m, const double eye[3]) {
  Camera c;
  c.eye_rel = glm::dvec3(eye[0] - m.centre[0], eye[1] - m.centre[1], eye[2] - m.centre[2]);
  const double d = glm::length(c.eye_rel);
  const glm::dvec3 dir = -c.eye_rel / d;
  const glm::dvec3 up = std::fabs(dir.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dmat4 view = glm::lookAt(c.eye_rel, glm::dvec3(0.0), up);
  const glm::dmat4 proj = glm::perspective(glm::radians(40.0), 1.0, 0.05 * (d - m.radius), d + 2 * m.radius);
  c.mvp = proj * view;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) c.mvp_f[4 * col + row] = static_cast<float>(c.mvp[col][row]);
  return c;
}

WindingImage stencil_of(const Contours& c, const Model& model, const Camera& cam, int size) {
  const Fans f = build_fans(c, model.raw.positions.data(), model.mesh.centre);
  return rasterize_winding(f.triangles.data(), f.triangle_count(), cam.mvp_f, size, size);
}

// A world ray (relative to the centre) through the centre of pixel (i, j): from the float MVP,
// inverted in double.
void pixel_ray(const float mvp_f[16], int i, int j, int W, int H, glm::dvec3* from, glm::dvec3* dir) {
  glm::dmat4 m;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m[col][row] = mvp_f[4 * col + row];
  const glm::dmat4 inv = glm::inverse(m);
  const double x = (i + 0.5) / W * 2 - 1, y = (j + 0.5) / H * 2 - 1;
  const glm::dvec4 a = inv * glm::dvec4(x, y, -1, 1), b = inv * glm::dvec4(x, y, 1, 1);
  *from = glm::dvec3(a) / a.w;
  *dir = glm::normalize(glm::dvec3(b) / b.w - *from);
}

std::vector<double> eyes_for(const SilhouetteMesh& m, std::size_t n, std::uint64_t seed) {
  return random_view_eyes(m.centre, m.radius, n, seed, 3.0);
}

float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// Window coordinates (W x H viewport) to NDC, z = 0: a triangle for the identity MVP.
std::vector<float> window_triangle(double W, double H, std::initializer_list<double> xy) {
  std::vector<float> t;
  const double* p = xy.begin();
  for (int k = 0; k < 3; ++k) {
    t.push_back(static_cast<float>(p[2 * k] / W * 2 - 1));
    t.push_back(static_cast<float>(p[2 * k + 1] / H * 2 - 1));
    t.push_back(0.0f);
  }
  return t;
}

}  // namespace

// --- Contours --------------------------------------------------------------------------------

TEST(Contours, ShuffledSquareIsOneLoopWhateverTheOrder) {
  const Edges square = loop_edges({10, 11, 12, 13});
  Edges e = square;
  std::mt19937 gen(1);
  Contours first;
  for (int trial = 0; trial < 12; ++trial) {
    std::shuffle(e.begin(), e.end(), gen);
    const Contours c = build_contours(e.data(), e.size());
    ASSERT_EQ(c.loops(), 1u);
    EXPECT_EQ(c.edge_count(), 4u);
    expect_contours_of(square, c);
    if (trial == 0) first = c;
    EXPECT_EQ(c.vertices, first.vertices) << "the result depends on the input order";
  }
}

TEST(Contours, FigureEightSplitsAtTheTouchingVertex) {
  // Two triangles touching at vertex 0, which has two outgoing and two incoming edges.
  Edges e = loop_edges({0, 1, 2});
  const Edges b = loop_edges({0, 3, 4});
  e.insert(e.end(), b.begin(), b.end());
  for (int order = 0; order < 2; ++order) {
    const Contours c = build_contours(e.data(), e.size());
    EXPECT_EQ(c.loops(), 2u);
    expect_contours_of(e, c);
    std::reverse(e.begin(), e.end());
  }
  // Crossing at vertex 0 the other way: 1->0->3 and 4->0->2, where the smallest-target walk
  // mixes the two contours; still two simple loops using every edge once.
  const Edges x = {pack_directed_edge(1, 0), pack_directed_edge(0, 3), pack_directed_edge(3, 4),
                   pack_directed_edge(4, 0), pack_directed_edge(0, 2), pack_directed_edge(2, 1)};
  const Contours c = build_contours(x.data(), x.size());
  EXPECT_EQ(c.loops(), 2u);
  expect_contours_of(x, c);
}

TEST(Contours, ManyLoopsSharingVerticesUseEveryEdgeOnce) {
  std::mt19937 gen(5);
  for (int trial = 0; trial < 50; ++trial) {
    // Random simple cycles on a few vertices: they share many vertices (degree up to ~10).
    Edges e;
    std::vector<std::uint32_t> ids(12);
    for (std::uint32_t i = 0; i < ids.size(); ++i) ids[i] = 1000 * i + 7;
    const int cycles = 1 + trial % 6;
    for (int k = 0; k < cycles; ++k) {
      std::shuffle(ids.begin(), ids.end(), gen);
      const std::size_t len = 2 + gen() % 10;
      const Edges l = loop_edges(std::vector<std::uint32_t>(ids.begin(), ids.begin() + len));
      e.insert(e.end(), l.begin(), l.end());
    }
    std::shuffle(e.begin(), e.end(), gen);
    const Contours c = build_contours(e.data(), e.size());
    expect_contours_of(e, c);
  }
}

TEST(Contours, UnbalancedInputThrows) {
  const Edges open = {pack_directed_edge(0, 1), pack_directed_edge(1, 2)};
  EXPECT_THROW(build_contours(open.data(), open.size()), std::invalid_argument);
  Edges extra_out = loop_edges({0, 1, 2});
  extra_out.push_back(pack_directed_edge(0, 5));
  EXPECT_THROW(build_contours(extra_out.data(), extra_out.size()), std::invalid_argument);
  Edges extra_in = loop_edges({0, 1, 2});
  extra_in.push_back(pack_directed_edge(5, 0));
  EXPECT_THROW(build_contours(extra_in.data(), extra_in.size()), std::invalid_argument);
  // A loop with one edge reversed: balanced in count at no vertex.
  Edges flipped = loop_edges({0, 1, 2, 3});
  flipped[2] = pack_directed_edge(3, 2);
  EXPECT_THROW(build_contours(flipped.data(), flipped.size()), std::invalid_argument);
}

TEST(Contours, EmptyInputHasNoLoops) {
  const Contours c = build_contours(nullptr, 0);
  EXPECT_EQ(c.loops(), 0u);
  EXPECT_EQ(c.edge_count(), 0u);
  ASSERT_EQ(c.loop_start.size(), 1u);
  EXPECT_EQ(c.loop_start[0], 0u);
}

namespace {

// The contours of the silhouettes of `model` from `views` eyes (eyes_for, `seed`), each of more
// than `min_edges` edges and checked by expect_contours_of: their loop counts, view by view.
std::vector<std::size_t> contour_loops(Model& model, std::size_t views, std::uint64_t seed, std::size_t min_edges) {
  std::vector<std::size_t> loops;
  const std::vector<double> eyes = eyes_for(model.mesh, views, seed);
  for (std::size_t v = 0; v < views; ++v) {
    const Edges e = model.silhouette(&eyes[3 * v]);
    EXPECT_GT(e.size(), min_edges) << "view " << v;
    const Contours c = build_contours(e.data(), e.size());
    expect_contours_of(e, c);
    loops.push_back(c.loops());
  }
  return loops;
}

}  // namespace

TEST(Contours, ConvexSphereSilhouetteIsExactlyOneLoop) {
  const std::vector<std::size_t> loops = contour_loops(sphere_model(), 20, 11, 10);
  for (std::size_t v = 0; v < loops.size(); ++v) EXPECT_EQ(loops[v], 1u) << "view " << v;
}

TEST(Contours, KnotSilhouettesCloseAndUseEveryEdgeOnce) {
  for (std::size_t loops : contour_loops(knot_model(), 5, 23, 100)) EXPECT_GE(loops, 1u);
}

// --- LoopDecomposition -----------------------------------------------------------------------

TEST(LoopDecomposition, EveryLoopShortAndTwoChordEdgesPerSplit) {
  Contours in;
  in.vertices.clear();
  in.loop_start = {0};
  for (std::uint32_t n : {3u, 4u, 5u, 17u, 100u, 1000u}) {  // loops of these lengths
    const std::uint32_t base = static_cast<std::uint32_t>(in.vertices.size());
    for (std::uint32_t i = 0; i < n; ++i) in.vertices.push_back(base + i);
    in.loop_start.push_back(static_cast<std::uint32_t>(in.vertices.size()));
  }
  const Edges original = contour_edges(in);
  for (std::size_t max_len : {3u, 4u, 7u, 16u, 64u, 5000u}) {
    const Contours out = decompose_loops(in, max_len);
    const std::size_t splits = out.loops() - in.loops();
    // The count without the loops (the Contours panel's table) is what the split makes.
    std::size_t predicted = 0;
    for (std::size_t k = 0; k < in.loops(); ++k) predicted += loops_after_split(in.loop_size(k), max_len);
    EXPECT_EQ(predicted, out.loops()) << "max " << max_len;
    EXPECT_EQ(out.edge_count(), in.edge_count() + 2 * splits) << "max " << max_len;
    for (std::size_t k = 0; k < out.loops(); ++k) {
      EXPECT_LE(out.loop_size(k), max_len);
      EXPECT_GE(out.loop_size(k), 3u);
    }
    // The output's edges are the original ones plus chords in opposite pairs.
    std::map<std::uint64_t, int> count;
    for (std::uint64_t e : contour_edges(out)) ++count[e];
    for (std::uint64_t e : original) {
      ASSERT_GT(count[e], 0) << "an original edge is missing";
      --count[e];
    }
    std::size_t chords = 0;
    for (const auto& [e, n] : count) {
      if (n == 0) continue;
      const std::uint64_t rev = pack_directed_edge(directed_target(e), directed_source(e));
      EXPECT_EQ(count[rev], n) << "a chord without its opposite";
      chords += n;
    }
    EXPECT_EQ(chords, 2 * splits);
    if (max_len >= 1000) { EXPECT_EQ(out.vertices, in.vertices); }
  }
  EXPECT_THROW(decompose_loops(in, 2), std::invalid_argument);
}

TEST(LoopDecomposition, StencilUnchangedOnSphereAndKnotSilhouettes) {
  const int size = 384;
  for (Model* model : {&sphere_model(), &knot_model()}) {
    const std::vector<double> eyes = eyes_for(model->mesh, 4, 31);
    for (std::size_t v = 0; v < 4; ++v) {
      const Edges e = model->silhouette(&eyes[3 * v]);
      const Contours c = build_contours(e.data(), e.size());
      const Camera cam = look_at_centre(model->mesh, &eyes[3 * v]);
      const WindingImage before = stencil_of(c, *model, cam, size);
      for (std::size_t max_len : {4u, 24u}) {
        const Contours d = decompose_loops(c, max_len);
        ASSERT_GT(d.loops(), c.loops());
        const WindingImage after = stencil_of(d, *model, cam, size);
        std::size_t compared = 0, differ = 0, nonzero = 0;
        for (std::size_t p = 0; p < before.winding.size(); ++p) {
          if (before.near_edge[p] || after.near_edge[p]) continue;
          ++compared;
          differ += before.winding[p] != after.winding[p];
          nonzero += before.winding[p] != 0;
        }
        EXPECT_EQ(differ, 0u) << "view " << v << ", max " << max_len;
        EXPECT_GT(compared, before.winding.size() / 2);
        EXPECT_GT(nonzero, 1000u) << "view " << v << ", max " << max_len;
      }
    }
  }
}

// --- Fans ------------------------------------------------------------------------------------

TEST(Fans, OneTrianglePerEdgeAboutTheCentroid) {
  Model& s = sphere_model();
  const std::vector<double> eyes = eyes_for(s.mesh, 1, 41);
  const Edges e = s.silhouette(&eyes[0]);
  const Contours c = decompose_loops(build_contours(e.data(), e.size()), 8);
  const double origin[3] = {0.25, -0.5, 1.0};
  const double* pos = s.raw.positions.data();
  const Fans f = build_fans(c, pos, origin);
  ASSERT_EQ(f.triangle_count(), c.edge_count());
  ASSERT_EQ(f.loop_first_triangle.size(), c.loops() + 1);
  for (std::size_t k = 0; k < c.loops(); ++k) {
    double centroid[3] = {0, 0, 0};
    for (std::uint32_t i = c.loop_start[k]; i < c.loop_start[k + 1]; ++i)
      for (int a = 0; a < 3; ++a) centroid[a] += pos[3 * c.vertices[i] + a] / c.loop_size(k);
    EXPECT_EQ(f.loop_first_triangle[k], c.loop_start[k]);
    for (std::uint32_t i = c.loop_start[k]; i < c.loop_start[k + 1]; ++i) {
      const std::uint32_t j = (i + 1 == c.loop_start[k + 1]) ? c.loop_start[k] : i + 1;
      const float* t = &f.triangles[9 * i];
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(t[a], centroid[a] - origin[a], 1e-6);
        EXPECT_NEAR(f.centroids[3 * k + a], centroid[a], 1e-12);
        EXPECT_EQ(t[3 + a], static_cast<float>(pos[3 * c.vertices[i] + a] - origin[a]));
        EXPECT_EQ(t[6 + a], static_cast<float>(pos[3 * c.vertices[j] + a] - origin[a]));
      }
    }
  }
}

TEST(Fans, FarFromTheOriginKeepsPrecision) {
  // A unit square 1e7 away: in float the absolute coordinates would round to whole units.
  const double off = 1e7;
  const std::vector<double> pos = {off + 0.0, off + 0.0, off, off + 1e-3, off + 0.0, off,
                                   off + 1e-3, off + 1e-3, off, off + 0.0, off + 1e-3, off};
  Contours c;
  c.vertices = {0, 1, 2, 3};
  c.loop_start = {0, 4};
  const double origin[3] = {off, off, off};
  const Fans f = build_fans(c, pos.data(), origin);
  ASSERT_EQ(f.triangle_count(), 4u);
  EXPECT_NEAR(f.triangles[0], 0.5e-3, 1e-9);  // centroid
  EXPECT_NEAR(f.triangles[1], 0.5e-3, 1e-9);
  EXPECT_NEAR(f.triangles[6 + 0], 1e-3, 1e-9);  // v_1 of the first triangle
  EXPECT_EQ(f.triangles[2], 0.0f);
}

// --- WindingRaster ---------------------------------------------------------------------------

TEST(WindingRaster, SingleTriangleCountsPlusOneCounterClockwiseMinusOneClockwise) {
  const int W = 64, H = 48;
  const std::vector<float> ccw = window_triangle(W, H, {8.3, 5.1, 55.7, 12.9, 20.2, 40.6});
  const WindingImage a = rasterize_winding(ccw.data(), 1, identity, W, H);
  // Reversed: v0, v2, v1.
  std::vector<float> cw = ccw;
  std::copy(ccw.begin() + 3, ccw.begin() + 6, cw.begin() + 6);
  std::copy(ccw.begin() + 6, ccw.begin() + 9, cw.begin() + 3);
  const WindingImage b = rasterize_winding(cw.data(), 1, identity, W, H);
  ASSERT_EQ(a.winding.size(), static_cast<std::size_t>(W * H));
  std::size_t inside = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      // Independent inside test: barycentric signs in the window coordinates given.
      const double px = i + 0.5, py = j + 0.5;
      const double X[3] = {8.3, 55.7, 20.2}, Y[3] = {5.1, 12.9, 40.6};
      bool in = true;
      for (int k = 0; k < 3; ++k)
        in = in && (X[(k + 1) % 3] - X[k]) * (py - Y[k]) - (Y[(k + 1) % 3] - Y[k]) * (px - X[k]) > 0;
      inside += in;
      EXPECT_EQ(a.at(i, j), -b.at(i, j));
      if (!a.near(i, j)) { EXPECT_EQ(a.at(i, j), in ? 1 : 0) << i << "," << j; }
    }
  // Area 0.5·|(47.4)(35.5) − (7.8)(11.9)| ≈ 795: the count is within a perimeter of it.
  EXPECT_NEAR(static_cast<double>(inside), 795.0, 130.0);
  EXPECT_EQ(a.at(25, 20), 1);
  EXPECT_EQ(b.at(25, 20), -1);
  EXPECT_EQ(a.at(60, 40), 0);
  EXPECT_EQ(a.at(1, 1), 0);
  // Degenerate: collinear vertices count nothing.
  const std::vector<float> flat = window_triangle(W, H, {2, 2, 30, 20, 58, 38});  // exact in float
  const WindingImage d = rasterize_winding(flat.data(), 1, identity, W, H);
  EXPECT_EQ(std::count(d.winding.begin(), d.winding.end(), 0), W * H);
}

TEST(WindingRaster, SquareOfTwoTrianglesCoversItsAreaAndMarksItsBoundary) {
  const int W = 64, H = 64;
  const double x0 = 10.3, x1 = 40.7, y0 = 12.2, y1 = 30.9;
  std::vector<float> t = window_triangle(W, H, {x0, y0, x1, y0, x1, y1});
  const std::vector<float> t2 = window_triangle(W, H, {x0, y0, x1, y1, x0, y1});
  t.insert(t.end(), t2.begin(), t2.end());
  const WindingImage img = rasterize_winding(t.data(), 2, identity, W, H);
  long total = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const double px = i + 0.5, py = j + 0.5;
      const bool in = px > x0 && px < x1 && py > y0 && py < y1;
      const double to_boundary =
          in ? std::min({px - x0, x1 - px, py - y0, y1 - py})
             : std::hypot(std::max({x0 - px, 0.0, px - x1}), std::max({y0 - py, 0.0, py - y1}));
      // Distance to the diagonal (x0, y0)-(x1, y1), inside the square.
      const double dx = x1 - x0, dy = y1 - y0;
      const double to_diag = std::fabs(dx * (py - y0) - dy * (px - x0)) / std::hypot(dx, dy);
      EXPECT_GE(img.at(i, j), 0);
      EXPECT_LE(img.at(i, j), 1);
      total += img.at(i, j);
      if (to_boundary <= 0.5) { EXPECT_TRUE(img.near(i, j)) << i << "," << j; }
      if (to_boundary > 0.5 + 1e-9 && !(in && to_diag <= 0.5)) { EXPECT_FALSE(img.near(i, j)) << i << "," << j; }
      if (!img.near(i, j)) { EXPECT_EQ(img.at(i, j), in ? 1 : 0) << i << "," << j; }
    }
  const double area = (x1 - x0) * (y1 - y0), perimeter = 2 * (x1 - x0 + y1 - y0);
  EXPECT_NEAR(static_cast<double>(total), area, perimeter);
  EXPECT_EQ(total, 31 * 19);  // centres i + 0.5 in (10.3, 40.7): 31 columns; (12.2, 30.9): 19 rows
}

TEST(WindingRaster, PixelCentresExactlyOnAnEdgeCountZero) {
  // The reference counts centres strictly inside; those exactly on an edge (here the left edge
  // x = 10.5 and the shared diagonal of two triangles through centres) get 0 and are near_edge.
  const int W = 64, H = 64;
  std::vector<float> t = window_triangle(W, H, {10.5, 10.5, 50.5, 10.5, 50.5, 50.5});
  const std::vector<float> t2 = window_triangle(W, H, {10.5, 10.5, 50.5, 50.5, 10.5, 50.5});
  t.insert(t.end(), t2.begin(), t2.end());
  const WindingImage img = rasterize_winding(t.data(), 2, identity, W, H);
  for (int j = 11; j < 50; ++j) {
    EXPECT_EQ(img.at(10, j), 0) << j;  // on the left edge
    EXPECT_TRUE(img.near(10, j));
    EXPECT_EQ(img.at(11, j), j == 11 ? 0 : 1) << j;  // (11, 11) is on the diagonal
    EXPECT_EQ(img.at(j, j), 0) << j;  // on the diagonal x = y
    EXPECT_TRUE(img.near(j, j));
    if (j > 12 && j < 49) {  // away from the corners
      EXPECT_EQ(img.at(j - 1, j), 1);
      EXPECT_EQ(img.at(j + 1, j), 1);
    }
  }
}

TEST(WindingRaster, ConvexSphereFanIsPlusOneExactlyInsideTheSilhouette) {
  Model& s = sphere_model();
  const int size = 256;
  const std::vector<double> eyes = eyes_for(s.mesh, 6, 53);
  for (std::size_t v = 0; v < 6; ++v) {
    const Edges e = s.silhouette(&eyes[3 * v]);
    const Contours c = build_contours(e.data(), e.size());
    ASSERT_EQ(c.loops(), 1u);
    const Camera cam = look_at_centre(s.mesh, &eyes[3 * v]);
    const WindingImage img = stencil_of(c, s, cam, size);
    // Looking at the centre, the sphere of radius R seen from distance d is the circle about the
    // image centre of radius tan(asin(R/d)) / tan(20°) · size/2.
    const double d = glm::length(cam.eye_rel), R = s.mesh.radius;
    const double r_px = std::tan(std::asin(R / d)) / std::tan(glm::radians(20.0)) * size / 2;
    std::size_t compared = 0, wrong = 0, inside = 0;
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        glm::dvec3 o, dir;
        pixel_ray(cam.mvp_f, i, j, size, size, &o, &dir);
        // Ray–sphere (centre at the origin of these coordinates): closest approach of the line.
        const double tc = -glm::dot(o, dir);
        const bool hit = tc > 0 && glm::length(o + tc * dir) < R;
        const double to_circle = std::fabs(std::hypot(i + 0.5 - size / 2.0, j + 0.5 - size / 2.0) - r_px);
        if (img.near(i, j) || to_circle <= 1.5) continue;
        ++compared;
        inside += hit;
        wrong += img.at(i, j) != (hit ? 1 : 0);
      }
    EXPECT_EQ(wrong, 0u) << "view " << v;
    // The fan's ~100 spokes meet at the centre, so near_edge covers about (spokes × r_px) pixels.
    EXPECT_GT(compared, static_cast<std::size_t>(size * size * 3 / 4));
    EXPECT_GT(static_cast<double>(inside), 0.5 * M_PI * r_px * r_px);
  }
}

TEST(WindingRaster, TrianglesCrossingTheNearPlaneAreClipped) {
  // Camera at the origin looking down -z, 60° fov; no view matrix.
  const int W = 96, H = 80;
  const glm::dmat4 proj = glm::perspective(glm::radians(60.0), double(W) / H, 0.1, 100.0);
  float mvp[16];
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) mvp[4 * col + row] = static_cast<float>(proj[col][row]);
  const std::vector<std::vector<float>> cases = {
      {-1, -1, -2, 1, -1, -2, 0, 1, 1},        // one vertex behind the eye
      {-1, -1, -2, 0.5f, 0.2f, 3, -0.3f, 1, 1},  // two behind
      {-2, -1, -1, 2, -1, -1, 0, 1, 0},        // one vertex exactly in the eye plane (w = 0)
      {0, -1, 2, 1, 1, 2, -1, 1, 2},           // wholly behind: nothing
      {-1, -1, -3, 1, -1, -3, 0, 1, -0.05f},   // in front, partly nearer than the near plane
  };
  for (std::size_t k = 0; k < cases.size(); ++k)
    for (int flip = 0; flip < 2; ++flip) {
      std::vector<float> t = cases[k];
      if (flip) std::swap_ranges(t.begin() + 3, t.begin() + 6, t.begin() + 6);
      const WindingImage img = rasterize_winding(t.data(), 1, mvp, W, H);
      const glm::dvec3 a(t[0], t[1], t[2]), b(t[3], t[4], t[5]), c(t[6], t[7], t[8]);
      const glm::dvec3 n = glm::cross(b - a, c - a);
      const int facing = glm::dot(n, -a) > 0 ? 1 : -1;  // the eye (origin) on the CCW side
      std::size_t covered = 0, wrong = 0;
      for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
          glm::dvec3 o, dir;
          pixel_ray(mvp, i, j, W, H, &o, &dir);
          dir = glm::normalize(o);  // the ray from the eye itself
          // Ray from the eye (origin) against the triangle's plane, then inside by edge signs.
          const double denom = glm::dot(n, dir);
          bool hit = false;
          if (denom != 0) {
            const double s = glm::dot(n, a) / denom;
            if (s > 0) {
              const glm::dvec3 q = s * dir;
              hit = glm::dot(glm::cross(b - a, q - a), n) > 0 && glm::dot(glm::cross(c - b, q - b), n) > 0 &&
                    glm::dot(glm::cross(a - c, q - c), n) > 0;
            }
          }
          if (img.near(i, j)) continue;
          covered += hit;
          wrong += img.at(i, j) != (hit ? facing : 0);
        }
      EXPECT_EQ(wrong, 0u) << "case " << k << (flip ? " flipped" : "");
      if (k == 3) EXPECT_EQ(std::count(img.winding.begin(), img.winding.end(), 0), W * H);
      else EXPECT_GT(covered, 50u) << "case " << k;
    }
}

TEST(WindingRaster, RejectsBadViewports) {
  const std::vector<float> t = window_triangle(8, 8, {1, 1, 7, 1, 4, 7});
  EXPECT_THROW(rasterize_winding(t.data(), 1, identity, 0, 8), std::invalid_argument);
  EXPECT_THROW(rasterize_winding(t.data(), 1, identity, 8, -1), std::invalid_argument);
  EXPECT_THROW(rasterize_winding(t.data(), 1, identity, 16385, 8), std::invalid_argument);
  EXPECT_NO_THROW(rasterize_winding(t.data(), 1, identity, 1, 1));
}
