// Silhouette clipping on Mesa llvmpipe (paper §6 and §7): the stencil read-back against the CPU
// winding-number reference, the clipped coverage against the original's, loop decomposition,
// and the antialiased alpha against a 4x4-supersampled original. Run under xvfb-run by ctest.
#include <gtest/gtest.h>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "gl_test_context.h"
#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"
#include "bake/bake_maps.h"
#include "render/offscreen_target.h"
#include "render/coverage_error.h"
#include "render/silhouette_clipping.h"
#include "stencil/contours.h"
#include "stencil/fans.h"
#include "stencil/loop_decomposition.h"
#include "stencil/winding_raster.h"
#include "io/image_io.h"
#include "test_support.h"

#include <nlohmann/json.hpp>

using namespace silclip;

namespace {

bool gl_ready() { return silclip_test::gl_test_context_current(); }


std::vector<RenderCamera> cameras(const RawMesh& m, int size) { return three_fixed_eyes(m, size, size); }

struct Frame {
  std::vector<std::uint8_t> rgba, stencil;
  FrameStats stats;
};

Frame render(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& cam) {
  OffscreenTarget t = create_offscreen_target(cam.width, cam.height);
  bind_offscreen_target(t);
  Frame f;
  f.stats = render_frame(scene, mode, cam);
  glFinish();
  f.rgba = read_rgba(t);
  f.stencil = read_stencil(t);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  destroy_offscreen_target(t);
  return f;
}

// The CPU reference of what render_frame puts in the stencil for this camera.
WindingImage cpu_winding(SilhouetteClippingScene& s, const RenderCamera& cam, std::size_t max_loop) {
  float eye[3];
  const double e[3] = {cam.eye.x, cam.eye.y, cam.eye.z};
  eye_to_local(s.silhouette_mesh, e, eye);
  const std::size_t n = extract_silhouette(s.forest, eye, s.edge_buffer.data());
  const Contours c = build_contours(s.edge_buffer.data(), n);
  const Contours loops = max_loop >= 3 ? decompose_loops(c, max_loop) : c;
  const double origin[3] = {s.original_buffers.origin.x, s.original_buffers.origin.y, s.original_buffers.origin.z};
  const Fans fans = build_fans(loops, s.original->positions.data(), origin);
  const glm::dvec3 centre(s.silhouette_mesh.centre[0], s.silhouette_mesh.centre[1], s.silhouette_mesh.centre[2]);
  const glm::mat4 mvp = camera_projection(cam, centre, s.silhouette_mesh.radius) *
                        camera_model_view(cam, s.original_buffers.origin);
  return rasterize_winding(fans.triangles.data(), fans.triangle_count(), &mvp[0][0], cam.width, cam.height);
}

// The scene over `original` and its coarse hull, destroyed when it goes out of scope.
struct ScopedScene : SilhouetteClippingScene {
  ScopedScene(const RawMesh& original, const RawMesh& hull) { create_scene(*this, original, hull); }
  ~ScopedScene() { destroy_scene(*this); }
  ScopedScene(const ScopedScene&) = delete;
  ScopedScene& operator=(const ScopedScene&) = delete;
};

void expect_stencil_matches_cpu(const RawMesh& m) {
  ScopedScene scene(m, m);
  for (const RenderCamera& cam : cameras(m, 320)) {
    const Frame f = render(scene, RenderMode::Stencil, cam);
    ASSERT_FALSE(f.stats.fallback);
    const WindingImage ref = cpu_winding(scene, cam, scene.max_loop_length);
    std::size_t compared = 0, differ = 0, inside = 0;
    for (std::size_t i = 0; i < f.stencil.size(); ++i) {
      if (ref.near_edge[i]) continue;
      ++compared;
      inside += ref.winding[i] != 0;
      differ += static_cast<std::uint8_t>(ref.winding[i] & 0xFF) != f.stencil[i];
    }
    EXPECT_EQ(differ, 0u) << "of " << compared << " pixels compared";
    EXPECT_GT(inside, 1000u);
  }
}

struct CoverageFigures {
  double clipped = 0, coarse = 0;  // mismatched pixels / silhouette length in pixels (worst view)
};

CoverageFigures expect_clipped_coverage(const RawMesh& m, const std::string& name) {
  const RawMesh hull = outer_hull_mesh(m, 500);
  ScopedScene scene(m, hull);
  CoverageFigures worst;
  for (const RenderCamera& cam : cameras(m, 384)) {
    const Frame orig = render(scene, RenderMode::Original, cam);
    const Frame clipped = render(scene, RenderMode::Clipped, cam);
    const Frame coarse = render(scene, RenderMode::Coarse, cam);
    const double len = static_cast<double>(silhouette_length_px(orig.rgba, cam.width, cam.height));
    EXPECT_GT(len, 100);
    if (len <= 100) continue;
    const double c = static_cast<double>(coverage_mismatch_px(orig.rgba, clipped.rgba)) / len;
    const double k = static_cast<double>(coverage_mismatch_px(orig.rgba, coarse.rgba)) / len;
    EXPECT_LE(c, 0.5) << name << ": clipped coverage differs on " << c << " x the silhouette length";
    worst.clipped = std::max(worst.clipped, c);
    worst.coarse = std::max(worst.coarse, k);
    // Loop decomposition leaves the picture unchanged (up to pixels on fan edges).
    scene.max_loop_length = 0;
    const Frame whole = render(scene, RenderMode::Clipped, cam);
    scene.max_loop_length = 64;
    EXPECT_LE(static_cast<double>(coverage_mismatch_px(whole.rgba, clipped.rgba)), 0.02 * len) << name;
  }
  std::printf("[ figure ] %s: mismatched coverage / silhouette length, worst of 3 views: clipped %.3f, coarse %.3f\n",
              name.c_str(), worst.clipped, worst.coarse);
  return worst;
}

}  // namespace

// The outer hull reaches beyond the original's bounding sphere; the depth range must hold it, or
// the near plane cuts its nearest faces open (seen: a hole with back faces showing at the middle
// of a 200-face sphere hull). Its picture covers every pixel the original's does.
// The near and far planes hold the whole bounding sphere when the camera looks past its centre
// (render --target, a pan, a pivot): every point of the sphere projects inside -w <= z <= w. The
// planes once came from the distance to the centre, which cut the near cap off such a view and
// showed the inside of the model through it.
TEST(RenderGl, TheClipPlanesHoldTheSphereWhenTheTargetIsOffItsCentre) {
  for (const glm::dvec3 target : {glm::dvec3(0.0), glm::dvec3(0.73269, 0.44487, 0.52368), glm::dvec3(0.9, -0.9, 0.3)}) {
    RenderCamera cam;
    cam.eye = {1.5254, 1.1104, 2.6421};
    cam.target = target;
    cam.width = cam.height = 512;
    const glm::dvec3 centre(0.0);
    const double radius = 1.0;
    const glm::dmat4 mvp = glm::dmat4(camera_projection(cam, centre, radius)) * glm::dmat4(camera_model_view(cam, centre));
    int outside = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {  // a Fibonacci sphere
      const double z = 1.0 - 2.0 * (i + 0.5) / n, rho = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
      const glm::dvec4 c = mvp * glm::dvec4(centre + radius * glm::dvec3(rho * std::cos(phi), rho * std::sin(phi), z), 1.0);
      if (c.z < -c.w * (1 + 1e-9) || c.z > c.w * (1 + 1e-9)) ++outside;
    }
    EXPECT_EQ(outside, 0) << "target " << target.x << "," << target.y << "," << target.z;
  }
}

TEST(RenderGl, CoarseHullBeyondTheBoundingSphereIsNotCutByTheNearPlane) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 core context";
  const RawMesh m = make_builtin_model("builtin:sphere?level=4");
  const RawMesh hull = outer_hull_mesh(m, 200);
  ScopedScene scene(m, hull);
  RenderCamera cam;
  cam.eye = {1.5, 0.9, 2.6};
  cam.width = cam.height = 300;
  const Frame original = render(scene, RenderMode::Original, cam);
  const Frame coarse = render(scene, RenderMode::Coarse, cam);
  std::size_t uncovered = 0, inside = 0;
  for (std::size_t i = 3; i < original.rgba.size(); i += 4) {
    inside += original.rgba[i] > 0;
    uncovered += original.rgba[i] > 0 && coarse.rgba[i] == 0;
  }
  EXPECT_GT(inside, 20000u);
  EXPECT_EQ(uncovered, 0u);
}

TEST(RenderGl, StencilEqualsTheCpuWindingReference) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  expect_stencil_matches_cpu(make_icosphere(4));
  expect_stencil_matches_cpu(make_builtin_model("builtin:knot"));
}

TEST(RenderGl, ClippedCoverageIsTheOriginalsOnKnotAndHoles3) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const CoverageFigures knot = expect_clipped_coverage(make_builtin_model("builtin:knot"), "builtin:knot");
  const CoverageFigures holes = expect_clipped_coverage(make_builtin_model("builtin:holes3"), "builtin:holes3");
  // The plain coarse hull is visibly wrong along the silhouette; clipping is what fixes it.
  EXPECT_GT(knot.coarse, knot.clipped);
  EXPECT_GT(holes.coarse, holes.clipped);
}

TEST(RenderGl, ClippedCoverageOnSharedModels) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  LoadOptions lo;
  lo.close_holes = lo.split_vertices = lo.require_closed = true;
  for (const char* rel : {"stanford-bunny.obj", "fandisk.obj", "cow.obj", "spot/spot_triangulated.obj"})
    expect_clipped_coverage(load_mesh(silclip_test::shared_model(rel), lo).mesh, rel);
}

TEST(RenderGl, AntialiasedAlphaFollowsSupersampledCoverage) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  const RawMesh hull = outer_hull_mesh(m, 500);
  ScopedScene scene(m, hull);
  for (const RenderCamera& cam : cameras(m, 256)) {
    RenderCamera big = cam;
    big.width *= 4;
    big.height *= 4;
    const Frame ss = render(scene, RenderMode::Original, big);
    const Frame aa = render(scene, RenderMode::ClippedAA, cam);
    // Reference coverage: the 4x4 box average of the supersampled original's coverage.
    double sum = 0;
    std::size_t n = 0;
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x) {
        int covered = 0;
        for (int dy = 0; dy < 4; ++dy)
          for (int dx = 0; dx < 4; ++dx)
            covered += ss.rgba[4 * (static_cast<std::size_t>(4 * y + dy) * big.width + 4 * x + dx) + 3] > 0;
        if (covered == 0 || covered == 16) continue;  // along the silhouette only
        const double ref = covered / 16.0;
        const double alpha = aa.rgba[4 * (static_cast<std::size_t>(y) * cam.width + x) + 3] / 255.0;
        sum += std::fabs(alpha - ref);
        ++n;
      }
    ASSERT_GT(n, 100u);
    EXPECT_LE(sum / static_cast<double>(n), 0.15) << "mean |alpha - coverage| along " << n << " silhouette pixels";
    std::printf("[ figure ] knot clipped-aa: mean |alpha - 4x4 coverage| = %.3f over %zu silhouette pixels\n",
                sum / static_cast<double>(n), n);
  }
}

TEST(RenderGl, EyeInsideTheConvexHullFallsBackToTheOriginal) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  ScopedScene scene(m, m);
  RenderCamera cam = cameras(m, 128)[0];
  const BoundingBox b = bounding_box(m);
  cam.eye = glm::dvec3(b.centre()[0], b.centre()[1], b.centre()[2]);  // the knot's centre: inside its hull
  cam.target = cam.eye + glm::dvec3(0, 0, -1);
  const Frame f = render(scene, RenderMode::Clipped, cam);
  EXPECT_TRUE(f.stats.fallback);
  const Frame outside = render(scene, RenderMode::Clipped, cameras(m, 128)[0]);
  EXPECT_FALSE(outside.stats.fallback);
  // Depth read-back: the original drawn from outside leaves depths below 1 exactly where it
  // covers the target.
  const RenderCamera view = cameras(m, 128)[0];
  OffscreenTarget t = create_offscreen_target(view.width, view.height);
  bind_offscreen_target(t);
  render_frame(scene, RenderMode::Original, view);
  glFinish();
  const std::vector<float> depth = read_depth(t);
  const std::vector<std::uint8_t> rgba = read_rgba(t);
  destroy_offscreen_target(t);
  std::size_t agree = 0, covered = 0;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    covered += rgba[4 * i + 3] > 0;
    agree += (depth[i] < 1.0f) == (rgba[4 * i + 3] > 0);
  }
  EXPECT_GT(covered, 500u);
  EXPECT_EQ(agree, depth.size());
}

TEST(RenderCli, EveryModeWritesATransparentPng) {
  const std::string dir = silclip_test::temp_dir("render_cli");
  for (const char* mode : {"original", "coarse", "clipped", "clipped-aa", "stencil", "contours"}) {
    const std::string out = dir + "/" + mode + ".png";
    const auto r = silclip_test::run_silclip(std::string("render builtin:sphere --mode ") + mode +
                                             " --faces 200 --eye 0.5,1,4 --size 160x128 -o " + out + " --json");
    ASSERT_EQ(r.exit_code, 0) << mode << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mode"], mode);
    EXPECT_EQ(j["fallback"], false);
    const ImageRGBA8 img = read_image_rgba8(out);
    ASSERT_EQ(img.width, 160);
    ASSERT_EQ(img.height, 128);
    // Transparent background (the corners), something drawn in the middle.
    EXPECT_EQ(img.pixels[3], 0) << mode;
    EXPECT_EQ(img.pixels[4 * (static_cast<std::size_t>(127) * 160 + 159) + 3], 0) << mode;
    std::size_t covered = 0;
    for (std::size_t i = 3; i < img.pixels.size(); i += 4) covered += img.pixels[i] > 0;
    EXPECT_GT(covered, 200u) << mode;
    if (std::string(mode) != "original" && std::string(mode) != "coarse") {
      EXPECT_GT(j["silhouette_edges"].get<int>(), 10) << mode;
      EXPECT_EQ(j["contours"], 1) << mode;  // a convex sphere: one loop
    }
  }
}

TEST(RenderGl, NormalMapBringsTheCoarseHullCloseToTheOriginal) {
  if (!gl_ready()) GTEST_SKIP() << "no GL 3.3 context";
  const RawMesh m = make_builtin_model("builtin:knot");
  const RawMesh hull = outer_hull_mesh(m, 500);
  BakeOptions bo;
  bo.texels_per_face = 512;
  const BakeResult bake = bake_maps(m, hull, bo);
  SilhouetteClippingScene plain, mapped;
  create_scene(plain, m, hull);
  create_scene(mapped, m, hull, &bake);
  for (const RenderCamera& cam : cameras(m, 256)) {
    const Frame orig = render(plain, RenderMode::Original, cam);
    const Frame a = render(plain, RenderMode::Clipped, cam);
    const Frame b = render(mapped, RenderMode::Clipped, cam);
    // Mean colour difference to the original over the pixels all three cover.
    double da = 0, db = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < orig.rgba.size(); i += 4) {
      if (!orig.rgba[i + 3] || !a.rgba[i + 3] || !b.rgba[i + 3]) continue;
      for (int k = 0; k < 3; ++k) {
        da += std::abs(orig.rgba[i + k] - a.rgba[i + k]);
        db += std::abs(orig.rgba[i + k] - b.rgba[i + k]);
      }
      ++n;
    }
    ASSERT_GT(n, 1000u);
    da /= 3.0 * n, db /= 3.0 * n;
    EXPECT_LT(db, 0.75 * da) << "normal-mapped " << db << " vs vertex normals " << da << " (mean |ΔRGB|, 0..255)";
    std::printf("[ figure ] knot clipped, mean |ΔRGB| to the original: vertex normals %.2f, normal map %.2f\n", da, db);
  }
  destroy_scene(plain);
  destroy_scene(mapped);
}
