// Tests for render/orbit_camera.h: the viewer's turntable camera (pure math, no GL).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "render/orbit_camera.h"
#include "render/view_flags.h"

using silclip::OrbitCamera;

namespace {

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// The rotation part is orthonormal with determinant +1.
void expect_rigid(const glm::dmat4& view) {
  const glm::dmat3 r(view);
  const glm::dmat3 rtr = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rtr[c][k], c == k ? 1.0 : 0.0, 1e-12);
  EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
}

// Clip coordinates of world point p.
glm::dvec4 to_clip(const OrbitCamera& cam, double aspect, const glm::dvec3& p) {
  return silclip::projection_matrix(cam, aspect) * silclip::view_matrix(cam) * glm::dvec4(p, 1.0);
}

bool in_frustum(const glm::dvec4& clip) {
  return clip.w > 0 && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w &&
         std::abs(clip.z) <= clip.w;
}

std::vector<glm::dvec3> corners(const glm::dvec3& lo, const glm::dvec3& hi) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k < 8; ++k)
    out.emplace_back((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
  return out;
}

struct Box {
  glm::dvec3 lo, hi;
};

const Box kBoxes[] = {
    {{-1, -1, -1}, {1, 1, 1}},
    {{-3, -0.2, -0.5}, {3, 0.2, 0.5}},        // long and thin
    {{0, 0, 0}, {2, 2, 0}},                   // flat
    {{1e6, -2e6, 3e5}, {1e6 + 4, -2e6 + 1, 3e5 + 2}},  // far from the origin
    {{-1e-4, -1e-4, -1e-4}, {1e-4, 1e-4, 1e-4}},        // tiny
};
const double kAspects[] = {0.4, 1.0, 1.6, 3.0};
const double kAngles[][2] = {{0, 0}, {0.5236, 0.3491}, {2.5, -1.2}, {-1.0, 1.5}, {3.1, 0.0}};

}  // namespace

TEST(OrbitCamera, FramingPutsTheWholeBoxInTheFrustum) {
  for (const Box& b : kBoxes)
    for (double aspect : kAspects)
      for (const auto& a : kAngles) {
        OrbitCamera cam;
        cam.yaw = a[0];
        cam.pitch = a[1];
        silclip::frame_bounds(cam, b.lo, b.hi, aspect);
        EXPECT_EQ(cam.target, 0.5 * (b.lo + b.hi));
        double max_ndc = 0;
        for (const glm::dvec3& p : corners(b.lo, b.hi)) {
          const glm::dvec4 clip = to_clip(cam, aspect, p);
          EXPECT_TRUE(in_frustum(clip)) << "aspect " << aspect << " yaw " << a[0];
          max_ndc = std::max({max_ndc, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
        }
        // Tight: some corner touches the margin (10% of the half-screen).
        EXPECT_NEAR(max_ndc, 0.9, 1e-6);
      }
}

TEST(OrbitCamera, FramingOnPointsIsInsideAndNoFartherThanTheBox) {
  // A ring in the XY plane: its box is much larger in projection than the ring itself.
  std::vector<double> xyz;
  for (int i = 0; i < 64; ++i) {
    const double t = 2 * M_PI * i / 64;
    xyz.insert(xyz.end(), {3 * std::cos(t), 3 * std::sin(t), 0.3 * std::sin(3 * t)});
  }
  const glm::dvec3 lo(-3, -3, -0.3), hi(3, 3, 0.3);
  OrbitCamera box_cam, pts_cam;
  silclip::reset_camera(box_cam, lo, hi, 1.5);
  pts_cam.yaw = box_cam.yaw;
  pts_cam.pitch = box_cam.pitch;
  silclip::frame_points(pts_cam, lo, hi, 1.5, xyz.data(), xyz.size() / 3);
  EXPECT_LE(pts_cam.distance, box_cam.distance);
  EXPECT_EQ(pts_cam.target, box_cam.target);
  for (std::size_t i = 0; i < xyz.size() / 3; ++i)
    EXPECT_TRUE(in_frustum(to_clip(pts_cam, 1.5, {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]})));
}

TEST(OrbitCamera, ResetRestoresTheDefaultViewAndFrames) {
  OrbitCamera cam;
  cam.yaw = 2.0;
  cam.pitch = -1.0;
  cam.target = {5, 5, 5};
  silclip::reset_camera(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  EXPECT_DOUBLE_EQ(cam.yaw, silclip::kDefaultYaw);
  EXPECT_DOUBLE_EQ(cam.pitch, silclip::kDefaultPitch);
  EXPECT_EQ(cam.target, glm::dvec3(0.0));
  EXPECT_GT(cam.distance, std::sqrt(3.0));  // the eye is outside the box's sphere here
}

TEST(OrbitCamera, ViewMatrixPutsTheEyeAtTheOriginLookingDownMinusZ) {
  OrbitCamera cam;
  cam.target = {1, 2, 3};
  cam.distance = 7;
  cam.yaw = 0.7;
  cam.pitch = -0.4;
  const glm::dmat4 v = silclip::view_matrix(cam);
  expect_rigid(v);
  const glm::dvec4 eye = v * glm::dvec4(silclip::camera_eye(cam), 1.0);
  const glm::dvec4 target = v * glm::dvec4(cam.target, 1.0);
  EXPECT_NEAR(glm::length(glm::dvec3(eye)), 0.0, 1e-12);
  EXPECT_NEAR(target.x, 0.0, 1e-12);
  EXPECT_NEAR(target.y, 0.0, 1e-12);
  EXPECT_NEAR(target.z, -7.0, 1e-12);
  // The horizon is level: world up has no component along camera right.
  EXPECT_NEAR(glm::dot(silclip::camera_right(cam), glm::dvec3(0, 1, 0)), 0.0, 1e-15);
  // Yaw 0, pitch 0: the eye is on +Z of the target.
  OrbitCamera front;
  EXPECT_NEAR(silclip::camera_eye(front).z, front.distance, 1e-15);
}

TEST(OrbitCamera, OriginOffsetGivesTheSameEyeSpace) {
  OrbitCamera cam;
  silclip::frame_bounds(cam, {1e6, -2e6, 3e5}, {1e6 + 4, -2e6 + 1, 3e5 + 2}, 1.3);
  const glm::dvec3 origin(1e6 + 2, -2e6 + 0.5, 3e5 + 1);
  const glm::dvec3 p(1e6 + 3.25, -2e6 + 0.75, 3e5 + 0.5);
  const glm::dvec4 a = silclip::view_matrix(cam) * glm::dvec4(p, 1.0);
  const glm::dvec4 b = silclip::view_matrix(cam, origin) * glm::dvec4(p - origin, 1.0);
  EXPECT_NEAR(glm::length(glm::dvec3(a - b)), 0.0, 1e-8);
  // The float matrix the renderer uploads keeps sub-millimetre accuracy near the origin.
  const glm::mat4 f(silclip::view_matrix(cam, origin));
  const glm::vec4 c = f * glm::vec4(glm::vec3(p - origin), 1.0f);
  EXPECT_NEAR(glm::length(glm::dvec3(a) - glm::dvec3(glm::vec3(c))), 0.0, 1e-5);
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndTheTarget) {
  OrbitCamera cam;
  cam.target = {0.5, -1, 2};
  cam.distance = 4.5;
  const glm::dvec3 target = cam.target;
  for (int i = 0; i < 100; ++i) {
    silclip::orbit(cam, 0.37 * (i % 7 - 3), 0.21 * (i % 5 - 2));
    EXPECT_NEAR(glm::length(silclip::camera_eye(cam) - cam.target), 4.5, 1e-12);
    EXPECT_EQ(cam.target, target);
    EXPECT_LE(std::abs(cam.yaw), M_PI + 1e-12);  // wrapped, never grows without bound
  }
}

TEST(OrbitCamera, PitchIsClamped) {
  OrbitCamera cam;
  silclip::orbit(cam, 0, 10.0);
  EXPECT_DOUBLE_EQ(cam.pitch, cam.max_pitch);
  silclip::orbit(cam, 0, 0.1);
  EXPECT_DOUBLE_EQ(cam.pitch, cam.max_pitch);
  silclip::orbit(cam, 0, -25.0);
  EXPECT_DOUBLE_EQ(cam.pitch, -cam.max_pitch);
  EXPECT_LT(cam.max_pitch, M_PI / 2);
}

TEST(OrbitCamera, NoNaNAtThePoles) {
  for (double pitch : {M_PI / 2, -M_PI / 2, 1.5533430, -1.5533430}) {
    OrbitCamera cam;
    cam.yaw = 0.3;
    cam.pitch = pitch;  // even exactly at the pole (bypassing the clamp)
    const glm::dmat4 v = silclip::view_matrix(cam);
    ASSERT_TRUE(finite(v));
    expect_rigid(v);
    ASSERT_TRUE(finite(silclip::projection_matrix(cam, 1.0)));
    silclip::pan(cam, 10, -5, 800);
    silclip::orbit(cam, 0.1, 0.1);
    EXPECT_TRUE(finite(silclip::view_matrix(cam)));
    EXPECT_TRUE(std::isfinite(cam.target.x + cam.target.y + cam.target.z));
  }
  // Non-finite input leaves the camera as it was.
  OrbitCamera cam;
  const OrbitCamera before = cam;
  silclip::orbit(cam, NAN, 0.1);
  silclip::pan(cam, INFINITY, 0, 800);
  silclip::zoom(cam, NAN);
  EXPECT_EQ(cam.yaw, before.yaw);
  EXPECT_EQ(cam.pitch, before.pitch);
  EXPECT_EQ(cam.target, before.target);
  EXPECT_EQ(cam.distance, before.distance);
}

TEST(OrbitCamera, PanMovesTheTargetInTheViewPlaneAndFollowsTheCursor) {
  OrbitCamera cam;
  silclip::reset_camera(cam, {-1, -2, -1}, {3, 1, 2}, 1.6);
  const double height = 800, width = 1.6 * height;
  const glm::dvec3 t0 = cam.target, e0 = silclip::camera_eye(cam), back = silclip::camera_back(cam);
  const double d0 = cam.distance;
  const double dx = 40, dy = -25;
  silclip::pan(cam, dx, dy, height);
  const glm::dvec3 delta = cam.target - t0;
  EXPECT_NEAR(glm::dot(delta, back), 0.0, 1e-12);                 // in the view plane
  EXPECT_NEAR(glm::length(silclip::camera_eye(cam) - e0 - delta), 0.0, 1e-12);  // eye moves too
  EXPECT_DOUBLE_EQ(cam.distance, d0);
  EXPECT_NEAR(glm::length(delta),
              std::hypot(dx, dy) * silclip::units_per_pixel(cam, height), 1e-12);
  // The old target, at the target's depth, is now dx right and dy down on the screen.
  const glm::dvec4 clip = to_clip(cam, width / height, t0);
  const double sx = (clip.x / clip.w) * 0.5 * width;   // pixels right of the centre
  const double sy = -(clip.y / clip.w) * 0.5 * height;  // pixels below the centre
  EXPECT_NEAR(sx, dx, 1e-9);
  EXPECT_NEAR(sy, dy, 1e-9);
  // Farther away, the same drag pans proportionally farther.
  OrbitCamera far = cam;
  far.distance *= 3;
  const glm::dvec3 t1 = far.target;
  silclip::pan(far, dx, dy, height);
  EXPECT_NEAR(glm::length(far.target - t1), 3 * glm::length(delta), 1e-9);
}

TEST(OrbitCamera, ZoomIsExponentialAndClamped) {
  OrbitCamera cam;
  silclip::frame_bounds(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  const double d0 = cam.distance;
  silclip::zoom(cam, 1);
  const double d1 = cam.distance;
  silclip::zoom(cam, 1);
  EXPECT_LT(d1, d0);
  EXPECT_NEAR(cam.distance / d1, d1 / d0, 1e-12);  // the same ratio per notch
  silclip::zoom(cam, -2);
  EXPECT_NEAR(cam.distance, d0, 1e-12);            // in and out cancel
  const glm::dvec3 t = cam.target;
  silclip::zoom(cam, 1000);
  EXPECT_DOUBLE_EQ(cam.distance, cam.min_distance);
  EXPECT_GT(cam.min_distance, 0.0);
  silclip::zoom(cam, -1000);
  EXPECT_DOUBLE_EQ(cam.distance, cam.max_distance);
  EXPECT_EQ(cam.target, t);  // a dolly towards the target never moves it
}

TEST(OrbitCamera, ClipPlanesEncloseTheSceneOrFallBackInside) {
  OrbitCamera cam;
  silclip::frame_bounds(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  double n = 0, f = 0;
  silclip::clip_planes(cam, &n, &f);
  const double to_center = glm::length(silclip::camera_eye(cam) - cam.scene_center);
  EXPECT_GT(n, 0.0);
  EXPECT_LE(n, to_center - cam.scene_radius);
  EXPECT_GE(f, to_center + cam.scene_radius);
  silclip::zoom(cam, 1000);  // the eye inside the scene sphere
  silclip::clip_planes(cam, &n, &f);
  EXPECT_GT(n, 0.0);
  EXPECT_LT(n, f);
  EXPECT_TRUE(finite(silclip::projection_matrix(cam, 1.0)));
}

// With the target panned off the scene's centre, the planes still hold every point of the
// scene's sphere: depths along the view direction, not distances to the centre.
TEST(OrbitCamera, ClipPlanesHoldTheSceneWhenTheTargetIsOffItsCentre) {
  OrbitCamera cam;
  silclip::frame_bounds(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  cam.target = cam.scene_center + glm::dvec3(0.8, -0.5, 0.4);
  cam.distance = 2.5;
  for (double yaw : {0.0, 0.7, 2.0, 4.0}) {
    cam.yaw = yaw;
    double n = 0, f = 0;
    silclip::clip_planes(cam, &n, &f);
    const glm::dmat4 view = silclip::view_matrix(cam);
    for (int i = 0; i < 2000; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / 2000, rho = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
      const glm::dvec3 p = cam.scene_center + cam.scene_radius * glm::dvec3(rho * std::cos(phi), rho * std::sin(phi), z);
      const double depth = -(view * glm::dvec4(p, 1.0)).z;
      if (depth <= 0) continue;  // behind the eye: the eye is inside the sphere there
      ASSERT_GE(depth, n * (1 - 1e-12)) << "yaw " << yaw << ": a point nearer than the near plane";
      ASSERT_LE(depth, f * (1 + 1e-12)) << "yaw " << yaw << ": a point beyond the far plane";
    }
  }
}

// ---- free orbit, pivot, axis views, zoom and pan bounds, the view string ----

namespace {
void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

TEST(OrbitCamera, FreeOrbitGoesOverThePoleWithAnOrthonormalBasis) {
  OrbitCamera cam;
  silclip::reset_camera(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  const glm::dvec3 eye0 = silclip::camera_eye(cam);
  silclip::set_free_orbit(cam, true);
  // Switching keeps the view.
  expect_near(silclip::camera_eye(cam), eye0, 1e-12);
  // 200 small vertical drags: 2 radians, past the pole (a turntable stops at 89 degrees).
  for (int i = 0; i < 200; ++i) silclip::orbit(cam, 0.0, 0.01);
  const glm::dvec3 b = silclip::camera_back(cam), u = silclip::camera_up(cam), r = silclip::camera_right(cam);
  EXPECT_NEAR(glm::length(b), 1.0, 1e-12);
  EXPECT_NEAR(glm::length(u), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(b, u), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
  expect_rigid(silclip::view_matrix(cam));
  // Over the pole: the eye's elevation went up to 90 degrees and down the other side; the up
  // vector now points below the horizon's plane (the view is upside down for a turntable).
  EXPECT_LT(u.y, 0.0);
  // The angle turned is the drag's: back after 2 rad about the right axis.
  OrbitCamera tt;
  silclip::reset_camera(tt, {-1, -1, -1}, {1, 1, 1}, 1.0);
  const glm::dvec3 b0 = silclip::camera_back(tt);
  EXPECT_NEAR(std::acos(std::clamp(glm::dot(b, b0), -1.0, 1.0)), 2.0, 1e-9);
  // A turntable given the same drags stops at max_pitch.
  for (int i = 0; i < 200; ++i) silclip::orbit(tt, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(tt.pitch, tt.max_pitch);
  // Distance and target never change with the rotation.
  EXPECT_NEAR(glm::length(silclip::camera_eye(cam) - cam.target), cam.distance, 1e-12);
  // Back to the turntable: the view direction is kept where it can be (the roll dropped).
  silclip::orbit(cam, 0.0, 1.0);  // 3 rad in all: below the horizon on the far side
  const glm::dvec3 bf = silclip::camera_back(cam);
  silclip::set_free_orbit(cam, false);
  expect_near(silclip::camera_back(cam), bf, 1e-12);
  EXPECT_NEAR(silclip::camera_up(cam).y, std::cos(cam.pitch), 1e-12);  // level horizon
  // Non-finite drags are ignored in free orbit too.
  silclip::set_free_orbit(cam, true);
  const glm::dvec3 before = silclip::camera_back(cam);
  silclip::orbit(cam, std::nan(""), 0.0);
  expect_near(silclip::camera_back(cam), before, 0.0);
}

TEST(OrbitCamera, PivotLooksAtThePointFromTheSameEye) {
  for (bool free : {false, true}) {
    OrbitCamera cam;
    silclip::reset_camera(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
    silclip::set_free_orbit(cam, free);
    const glm::dvec3 eye = silclip::camera_eye(cam);
    const glm::dvec3 p(0.7, -0.4, 0.2);
    ASSERT_TRUE(silclip::set_pivot(cam, p));
    expect_near(cam.target, p, 0.0);
    expect_near(silclip::camera_eye(cam), eye, 1e-12);
    // An orbit now turns about p: the distance to p stays.
    silclip::orbit(cam, 0.4, -0.3);
    EXPECT_NEAR(glm::length(silclip::camera_eye(cam) - p), glm::length(eye - p), 1e-12);
    // p is at the centre of the picture.
    const glm::dvec4 clip = to_clip(cam, 1.0, p);
    EXPECT_NEAR(clip.x / clip.w, 0.0, 1e-12);
    EXPECT_NEAR(clip.y / clip.w, 0.0, 1e-12);
    // The eye itself or a non-finite point is refused, the camera unchanged.
    const OrbitCamera keep = cam;
    EXPECT_FALSE(silclip::set_pivot(cam, silclip::camera_eye(cam)));
    EXPECT_FALSE(silclip::set_pivot(cam, {std::nan(""), 0, 0}));
    expect_near(cam.target, keep.target, 0.0);
    EXPECT_EQ(cam.distance, keep.distance);
  }
  // A pivot nearer than the zoom allows: the eye backs off to min_distance along the line.
  OrbitCamera cam;
  silclip::frame_bounds(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  const glm::dvec3 p = silclip::camera_eye(cam) - 1e-6 * silclip::camera_back(cam);
  ASSERT_TRUE(silclip::set_pivot(cam, p));
  EXPECT_DOUBLE_EQ(cam.distance, cam.min_distance);
}

TEST(OrbitCamera, AxisViewsLookAlongTheAxes) {
  struct Case {
    silclip::AxisView v;
    bool opposite;
    glm::dvec3 back;
  };
  const Case cases[] = {{silclip::AxisView::Front, false, {0, 0, 1}}, {silclip::AxisView::Front, true, {0, 0, -1}},
                        {silclip::AxisView::Right, false, {1, 0, 0}}, {silclip::AxisView::Right, true, {-1, 0, 0}},
                        {silclip::AxisView::Top, false, {0, 1, 0}},   {silclip::AxisView::Top, true, {0, -1, 0}}};
  for (bool free : {false, true})
    for (const Case& c : cases) {
      OrbitCamera cam;
      silclip::reset_camera(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
      silclip::set_free_orbit(cam, free);
      silclip::orbit(cam, 0.3, 0.2);
      const glm::dvec3 target = cam.target;
      const double d = cam.distance;
      silclip::set_axis_view(cam, c.v, c.opposite);
      const double tol = (c.v == silclip::AxisView::Top && !free) ? 0.02 : 1e-12;  // turntable: 89 degrees
      expect_near(silclip::camera_back(cam), c.back, tol);
      expect_near(cam.target, target, 0.0);
      EXPECT_EQ(cam.distance, d);
      // Front and right views keep +Y up; the top view has -Z up (+Z from below).
      if (c.v != silclip::AxisView::Top) expect_near(silclip::camera_up(cam), {0, 1, 0}, 1e-12);
      else if (free) expect_near(silclip::camera_up(cam), {0, 0, c.opposite ? 1 : -1}, 1e-12);
      expect_rigid(silclip::view_matrix(cam));
    }
}

TEST(OrbitCamera, WheelZoomAndPanStayWithinTheModelsBounds) {
  OrbitCamera cam;
  silclip::frame_bounds(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  for (int i = 0; i < 1000; ++i) silclip::zoom(cam, 1.0);
  EXPECT_DOUBLE_EQ(cam.distance, cam.min_distance);
  for (int i = 0; i < 1000; ++i) silclip::zoom(cam, -1.0);
  EXPECT_DOUBLE_EQ(cam.distance, cam.max_distance);
  silclip::zoom(cam, std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(cam.distance, cam.max_distance);
  // A huge pan (far away, a long drag many times): the target stays within reach of the model.
  for (int i = 0; i < 100; ++i) silclip::pan(cam, 5000, -3000, 100);
  EXPECT_LE(glm::length(cam.target - cam.scene_center), silclip::kPanReach * cam.scene_radius * (1 + 1e-12));
  // Looking at a small box keeps the scene's sphere and the zoom's range.
  const double r = cam.scene_radius, lo = cam.min_distance, hi = cam.max_distance;
  silclip::look_at_box(cam, {0.1, 0.1, 0.1}, {0.1 + 1e-9, 0.1 + 1e-9, 0.1 + 1e-9}, 1.0);
  EXPECT_EQ(cam.scene_radius, r);
  EXPECT_EQ(cam.min_distance, lo);
  EXPECT_EQ(cam.max_distance, hi);
  EXPECT_DOUBLE_EQ(cam.distance, lo);
  expect_near(cam.target, {0.1 + 5e-10, 0.1 + 5e-10, 0.1 + 5e-10}, 1e-15);
}

TEST(OrbitCamera, PixelRayPassesThroughTheProjectedPoint) {
  OrbitCamera cam;
  silclip::reset_camera(cam, {-1, -2, -1}, {3, 1, 2}, 1.6);
  silclip::set_free_orbit(cam, true);
  silclip::orbit(cam, 0.3, 1.9);
  const double w = 640, h = 400;
  const glm::dvec3 p(0.4, -0.3, 0.9);
  const glm::dvec4 clip = to_clip(cam, w / h, p);
  const double x = (clip.x / clip.w + 1) * 0.5 * w, y = (1 - clip.y / clip.w) * 0.5 * h;
  glm::dvec3 o, d;
  silclip::pixel_ray(cam, w, h, x, y, &o, &d);
  const glm::dvec3 to_p = p - o;
  EXPECT_NEAR(glm::length(glm::cross(glm::normalize(d), to_p)), 0.0, 1e-9);
  EXPECT_GT(glm::dot(d, to_p), 0.0);
}

TEST(ViewFlags, RoundTripReproducesTheCamera) {
  for (bool free : {false, true}) {
    OrbitCamera cam;
    silclip::reset_camera(cam, {-1e3, 2e3, -1}, {-1e3 + 2, 2e3 + 1, 0.5}, 1.5);
    silclip::set_free_orbit(cam, free);
    silclip::orbit(cam, 0.123456789, free ? 2.2 : 0.3);
    silclip::pan(cam, 13.25, -7.5, 480);
    cam.fov_y = 0.61;
    const silclip::ViewFlags f = silclip::view_flags_of(cam, 720, 480, "clipped-aa", 500);
    const std::string s = silclip::format_view_flags(f);
    EXPECT_EQ(s.find("--up") != std::string::npos, free) << s;
    EXPECT_NE(s.find(" --size 720x480 --mode clipped-aa --faces 500"), std::string::npos) << s;
    silclip::ViewFlags g;
    std::string why;
    ASSERT_TRUE(silclip::parse_view_flags("silclip render model.obj " + s + " -o out.png", &g, &why)) << why;
    // %.17g: the doubles read back exactly.
    EXPECT_EQ(g.eye, f.eye);
    EXPECT_EQ(g.target, f.target);
    EXPECT_EQ(g.fov_deg, f.fov_deg);
    EXPECT_EQ(g.width, 720);
    EXPECT_EQ(g.height, 480);
    EXPECT_EQ(g.mode, "clipped-aa");
    EXPECT_EQ(g.faces, 500);
    OrbitCamera other;
    silclip::reset_camera(other, {-1e3, 2e3, -1}, {-1e3 + 2, 2e3 + 1, 0.5}, 1.5);
    ASSERT_TRUE(silclip::apply_view_flags(other, g, &why)) << why;
    const double scale = 1e-12 * glm::length(f.eye);
    expect_near(silclip::camera_eye(other), silclip::camera_eye(cam), scale);
    expect_near(other.target, cam.target, scale);
    expect_near(silclip::camera_up(other), silclip::camera_up(cam), 1e-12);
    EXPECT_NEAR(other.fov_y, cam.fov_y, 1e-15);
    EXPECT_EQ(other.free_orbit, free);
  }
}

TEST(ViewFlags, AStringThatDoesNotParseIsRefusedWithWhy) {
  OrbitCamera cam;
  silclip::reset_camera(cam, {-1, -1, -1}, {1, 1, 1}, 1.0);
  const struct {
    const char* text;
    const char* says;
  } bad[] = {
      {"", "needs --eye"},
      {"--eye 1,2,3", "needs --target"},
      {"--eye 1,2 --target 0,0,0", "--eye expects x,y,z"},
      {"--eye 1,2,3,4 --target 0,0,0", "--eye expects x,y,z"},
      {"--eye 1,nan,3 --target 0,0,0", "--eye expects x,y,z"},
      {"--eye 1,1e999,3 --target 0,0,0", "--eye expects x,y,z"},
      {"--eye 1,2,3 --target", "--target expects x,y,z"},
      {"--eye 1,2,3 --target 0,0,0 --fov 0", "--fov expects degrees"},
      {"--eye 1,2,3 --target 0,0,0 --fov x", "--fov expects degrees"},
      {"--eye 1,2,3 --target 0,0,0 --size 10x10", "--size expects"},
      {"--eye 1,2,3 --target 0,0,0 --mode shiny", "--mode is one of"},
      {"--eye 1,2,3 --target 0,0,0 --faces 2.5", "--faces expects"},
      {"--eye 1,2,3 --target 0,0,0 --zoom 3", "is not a view flag"},
      {"--eye 1,2,3 --target 1,2,3", "must differ"},
      {"--eye 0,0,3 --target 0,0,0 --up 0,0,1", "--up must not be"},
      {"--eye 0,0,3 --target 0,0,0 --up 0,0,0", "--up must not be"},
  };
  for (const auto& b : bad) {
    silclip::ViewFlags f;
    std::string why;
    EXPECT_FALSE(silclip::parse_view_flags(b.text, &f, &why)) << b.text;
    EXPECT_NE(why.find(b.says), std::string::npos) << b.text << " -> " << why;
    EXPECT_EQ(why.find('\n'), std::string::npos);
  }
  // Parses, but is not a view of this model: refused by apply, the camera unchanged.
  const OrbitCamera keep = cam;
  for (const char* text : {"--eye 1e9,0,0 --target 0,0,0", "--eye 1,0,0 --target 0.9999999,0,0",
                           "--eye 100,0,0 --target 90,0,0"}) {
    silclip::ViewFlags f;
    std::string why;
    ASSERT_TRUE(silclip::parse_view_flags(text, &f, &why)) << why;
    EXPECT_FALSE(silclip::apply_view_flags(cam, f, &why)) << text;
    EXPECT_FALSE(why.empty());
    EXPECT_EQ(cam.target, keep.target);
    EXPECT_EQ(cam.distance, keep.distance);
  }
  // Straight down without --up: free orbit with render's own up (+Z), not a clamped pitch.
  silclip::ViewFlags f;
  std::string why;
  ASSERT_TRUE(silclip::parse_view_flags("--eye 0,3,0 --target 0,0,0 --fov 40", &f, &why)) << why;
  ASSERT_TRUE(silclip::apply_view_flags(cam, f, &why)) << why;
  expect_near(silclip::camera_eye(cam), {0, 3, 0}, 1e-12);
  expect_near(silclip::camera_up(cam), {0, 0, 1}, 1e-12);
}
