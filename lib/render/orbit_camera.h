// silclip — OrbitCamera: the viewer's camera, as pure math (GLM, no GL).
//
// The camera looks at `target` from `distance` away. Turntable (the default): the eye sits at
// yaw `yaw` about the world up axis (+Y) and elevation `pitch` above the horizontal plane; the
// horizon stays level, and the pitch is kept strictly inside (-90°, 90°), so the basis never
// degenerates at the poles. Free orbit (`free_orbit`, a trackball): the camera's orientation is
// its own orthonormal basis (`free_back`, `free_up`), a drag turns it about the camera's own up
// and right axes, so it goes over the poles and may roll; switching back to the turntable keeps
// the view direction and levels the horizon. Everything is in double precision and in world coordinates; view_matrix() takes
// an `origin` so a renderer whose vertex buffers hold positions relative to the model's centre
// (to keep float precision at large offsets) gets a float-safe model-view matrix.
//
// Conventions: right-handed, camera looks along its -Z, OpenGL clip depth [-1, 1]. Screen
// deltas are in window units with y pointing down (as GLFW reports the cursor).
//
// Header-only so the GL-free test program can use it without linking silclip_render.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace silclip {

struct OrbitCamera {
  glm::dvec3 target{0.0};
  double distance = 3.0;      // eye to target
  double yaw = 0.0;           // radians about +Y; 0 puts the eye on +Z of the target
  double pitch = 0.0;         // radians above the horizontal plane, |pitch| <= max_pitch
  double fov_y = 0.6981317;   // vertical field of view, radians (40°, render's --fov default too)
  double max_pitch = 1.5533430;  // 89°: the turntable never flips over the pole
  double min_distance = 1e-3, max_distance = 1e3;  // zoom clamp, set by frame_bounds()
  glm::dvec3 scene_center{0.0};  // bounding sphere of what is drawn: near/far planes
  double scene_radius = 1.0;
  // Free orbit: the camera's back (target to eye) and up, unit and orthogonal; unused (and
  // kept equal to the turntable's) while free_orbit is off.
  bool free_orbit = false;
  glm::dvec3 free_back{0.0, 0.0, 1.0}, free_up{0.0, 1.0, 0.0};
};

// The view from a 3/4 angle above the model that reset_camera() restores.
constexpr double kDefaultYaw = 0.5235988;    // 30°
constexpr double kDefaultPitch = 0.3490659;  // 20°

// Unit vector from the target towards the eye.
inline glm::dvec3 camera_back(const OrbitCamera& c) {
  if (c.free_orbit) return c.free_back;
  const double cp = std::cos(c.pitch);
  return {cp * std::sin(c.yaw), std::sin(c.pitch), cp * std::cos(c.yaw)};
}
// Camera +X in world space; the turntable's depends on yaw only, so it is well defined at any
// pitch.
inline glm::dvec3 camera_right(const OrbitCamera& c) {
  if (c.free_orbit) return glm::cross(c.free_up, c.free_back);
  return {std::cos(c.yaw), 0.0, -std::sin(c.yaw)};
}
// Camera +Y in world space.
inline glm::dvec3 camera_up(const OrbitCamera& c) {
  if (c.free_orbit) return c.free_up;
  return glm::cross(camera_back(c), camera_right(c));
}
inline glm::dvec3 camera_eye(const OrbitCamera& c) {
  return c.target + c.distance * camera_back(c);
}

// World -> eye, for world positions given relative to `origin` (pass the offset that was
// subtracted from the vertex positions; zero for true world coordinates).
inline glm::dmat4 view_matrix(const OrbitCamera& c, const glm::dvec3& origin = glm::dvec3(0.0)) {
  const glm::dvec3 r = camera_right(c), u = camera_up(c), b = camera_back(c);
  const glm::dvec3 eye_rel = camera_eye(c) - origin;
  glm::dmat4 m(1.0);  // column-major: m[col][row]
  for (int i = 0; i < 3; ++i) {
    m[i][0] = r[i];
    m[i][1] = u[i];
    m[i][2] = b[i];
  }
  m[3][0] = -glm::dot(r, eye_rel);
  m[3][1] = -glm::dot(u, eye_rel);
  m[3][2] = -glm::dot(b, eye_rel);
  return m;
}

// Near and far planes that enclose the scene's bounding sphere from the current eye; when the
// eye is inside the sphere the near plane falls back to a small fraction of the far plane.
// Depths are along the view direction: with the target off the scene's centre (a pan, a
// pivot), the sphere's nearest depth is the centre's depth minus r, less than its distance
// minus r, which would cut the near cap off.
inline void clip_planes(const OrbitCamera& c, double* near_plane, double* far_plane) {
  const double depth = glm::dot(c.scene_center - camera_eye(c), -camera_back(c));
  const double r = 1.02 * c.scene_radius;
  const double f = std::max(depth + r, 1e-6);
  *far_plane = f;
  *near_plane = std::max(depth - r, f * 1e-4);
}

// Eye -> clip, perspective, aspect = width / height of the framebuffer.
inline glm::dmat4 projection_matrix(const OrbitCamera& c, double aspect) {
  double n = 0, f = 0;
  clip_planes(c, &n, &f);
  return glm::perspective(c.fov_y, aspect > 0 ? aspect : 1.0, n, f);
}

// Re-orthonormalises the free basis (rounding drifts it over many drags): back unit, up
// unit and orthogonal to it; a degenerate up is replaced by one orthogonal to back.
inline void orthonormalize_free(OrbitCamera& c) {
  glm::dvec3 b = c.free_back;
  if (!(glm::length(b) > 0) || !std::isfinite(glm::length(b))) b = {0.0, 0.0, 1.0};
  b = glm::normalize(b);
  glm::dvec3 u = c.free_up - glm::dot(c.free_up, b) * b;
  if (!(glm::length(u) > 1e-9) || !std::isfinite(glm::length(u))) {
    u = std::abs(b.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, -1);
    u -= glm::dot(u, b) * b;
  }
  c.free_back = b;
  c.free_up = glm::normalize(u);
}

// Yaw and pitch (turntable) of the view direction `back` (target to eye, any length); the
// pitch clamped to ±max_pitch. Leaves c unchanged for a zero or non-finite vector.
inline void set_turntable_from_back(OrbitCamera& c, const glm::dvec3& back) {
  const double len = glm::length(back);
  if (!(len > 0) || !std::isfinite(len)) return;
  const glm::dvec3 b = back / len;
  c.pitch = std::clamp(std::asin(std::clamp(b.y, -1.0, 1.0)), -c.max_pitch, c.max_pitch);
  if (std::abs(b.x) + std::abs(b.z) > 1e-12) c.yaw = std::atan2(b.x, b.z);
}

// Turns free orbit on or off with the view direction kept: on, the basis starts as the
// turntable's; off, yaw and pitch are those of the free view direction (the roll is dropped:
// the horizon is level again).
inline void set_free_orbit(OrbitCamera& c, bool on) {
  if (on == c.free_orbit) return;
  if (on) {
    c.free_back = camera_back(c);
    c.free_up = camera_up(c);
    c.free_orbit = true;
    orthonormalize_free(c);
  } else {
    const glm::dvec3 b = c.free_back;
    c.free_orbit = false;
    set_turntable_from_back(c, b);
  }
}

// Rotation: turntable, yaw about world up and pitch clamped to ±max_pitch; free orbit, d_yaw
// about the camera's up and d_pitch about its right axis (a trackball without a horizon).
// Radians.
inline void orbit(OrbitCamera& c, double d_yaw, double d_pitch) {
  if (!std::isfinite(d_yaw) || !std::isfinite(d_pitch)) return;
  if (c.free_orbit) {
    const glm::dvec3 u = c.free_up, r = camera_right(c);
    // Yaw: back turns about up. Pitch: back and up turn about right, eye rising for d_pitch > 0.
    glm::dvec3 b = std::cos(d_yaw) * c.free_back + std::sin(d_yaw) * r;
    const glm::dvec3 b2 = std::cos(d_pitch) * b + std::sin(d_pitch) * u;
    const glm::dvec3 u2 = std::cos(d_pitch) * u - std::sin(d_pitch) * b;
    c.free_back = b2;
    c.free_up = u2;
    orthonormalize_free(c);
    return;
  }
  c.yaw = std::remainder(c.yaw + d_yaw, 6.283185307179586);
  c.pitch = std::clamp(c.pitch + d_pitch, -c.max_pitch, c.max_pitch);
}

// The ray from the eye through the point (x, y) of a picture of width x height (x right, y
// down from the top left corner; a pixel's centre is at +0.5): origin the eye, direction not
// unit. The inverse of projection_matrix · view_matrix for the same aspect.
inline void pixel_ray(const OrbitCamera& c, double width, double height, double x, double y, glm::dvec3* origin,
                      glm::dvec3* direction) {
  const double w = std::max(width, 1.0), h = std::max(height, 1.0);
  const double t = std::tan(0.5 * c.fov_y);
  const double nx = 2.0 * x / w - 1.0, ny = 1.0 - 2.0 * y / h;
  *origin = camera_eye(c);
  *direction = -camera_back(c) + (nx * t * (w / h)) * camera_right(c) + (ny * t) * camera_up(c);
}

// World length of one window unit at the target's depth (viewport height in window units).
inline double units_per_pixel(const OrbitCamera& c, double viewport_height) {
  return 2.0 * c.distance * std::tan(0.5 * c.fov_y) / std::max(viewport_height, 1.0);
}

// How far the target may be panned from the scene's centre, in scene radii: the model stays
// in reach (turning the camera brings it back in view) however far one drags.
constexpr double kPanReach = 1.5;

// Keeps the target within kPanReach scene radii of the scene's centre.
inline void clamp_target(OrbitCamera& c) {
  const glm::dvec3 off = c.target - c.scene_center;
  const double len = glm::length(off), reach = kPanReach * c.scene_radius;
  if (!std::isfinite(len)) {
    c.target = c.scene_center;
  } else if (len > reach) {
    c.target = c.scene_center + off * (reach / len);
  }
}

// Moves target and eye together in the view plane so that the point under the cursor at the
// target's depth follows it: dx right, dy down, in window units; the target stays within
// kPanReach scene radii of the scene's centre (clamp_target).
inline void pan(OrbitCamera& c, double dx, double dy, double viewport_height) {
  if (!std::isfinite(dx) || !std::isfinite(dy)) return;
  const double s = units_per_pixel(c, viewport_height);
  c.target += s * (-dx * camera_right(c) + dy * camera_up(c));
  clamp_target(c);
}

// Exponential dolly towards the target: `steps` > 0 moves closer (one wheel notch = 1 step,
// about 15% of the distance), clamped to [min_distance, max_distance].
inline void zoom(OrbitCamera& c, double steps) {
  if (!std::isfinite(steps)) return;
  c.distance = std::clamp(c.distance * std::exp(-0.15 * steps), c.min_distance, c.max_distance);
}

// A new orbit pivot at world point p with the eye kept where it is: the camera turns to look
// at p (the point comes to the centre of the picture, as MeshLab's double-click does) and
// orbits about it from then on. The distance is clamped to [min_distance, max_distance]
// (the eye moves along the new view line when it was nearer or farther). Free orbit keeps its
// roll as far as the new direction allows. Returns false (camera unchanged) for a non-finite
// p or one at the eye.
inline bool set_pivot(OrbitCamera& c, const glm::dvec3& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  const glm::dvec3 eye = camera_eye(c);
  const glm::dvec3 back = eye - p;
  const double d = glm::length(back);
  if (!(d > 0) || !std::isfinite(d)) return false;
  c.target = p;
  c.distance = std::clamp(d, c.min_distance, c.max_distance);
  if (c.free_orbit) {
    c.free_back = back / d;
    orthonormalize_free(c);
  } else {
    set_turntable_from_back(c, back);
  }
  return true;
}

// The axis views (Blender's numpad 1 / 3 / 7): front looks along -Z (the eye on +Z), right
// along -X (the eye on +X), top down -Y (the eye on +Y); `opposite` the back, left and
// bottom views. The target and distance stay; in the turntable the top and bottom views are
// at ±max_pitch (the pole itself has no yaw), in free orbit exactly on the axis with up -Z
// (top) or +Z (bottom), as Blender has them.
enum class AxisView { Front, Right, Top };
inline void set_axis_view(OrbitCamera& c, AxisView which, bool opposite) {
  const double s = opposite ? -1.0 : 1.0;
  glm::dvec3 back(0.0), up(0.0, 1.0, 0.0);
  switch (which) {
    case AxisView::Front: back = {0.0, 0.0, s}; break;
    case AxisView::Right: back = {s, 0.0, 0.0}; break;
    case AxisView::Top: back = {0.0, s, 0.0}, up = {0.0, 0.0, -s}; break;
  }
  if (c.free_orbit) {
    c.free_back = back;
    c.free_up = up;
    orthonormalize_free(c);
    return;
  }
  if (which == AxisView::Top) {
    c.yaw = 0.0;
    c.pitch = s * c.max_pitch;
  } else {
    c.pitch = 0.0;
    c.yaw = std::atan2(back.x, back.z);
  }
}

// The frustum of camera c (its orientation and fov_y), at `aspect` = width / height, shrunk by
// `margin` (a fraction of the half-extent of the screen, 0 to 0.9) on every side.
struct FrustumFit {
  FrustumFit(const OrbitCamera& c, double aspect, double margin)
      : r(camera_right(c)), u(camera_up(c)), b(camera_back(c)) {
    if (!(aspect > 0) || !std::isfinite(aspect)) aspect = 1.0;
    const double shrink = 1.0 - std::clamp(margin, 0.0, 0.9);
    tan_y = std::tan(0.5 * c.fov_y) * shrink;
    tan_x = std::tan(0.5 * c.fov_y) * aspect * shrink;
  }
  // The least distance d from a centre, along b, of an eye whose shrunk frustum holds point p
  // (relative to that centre): p at (x, y, z) in the camera basis is inside when
  // |x| <= (d - z) tan_x and |y| <= (d - z) tan_y.
  double distance(const glm::dvec3& p) const {
    const double x = glm::dot(p, r), y = glm::dot(p, u), z = glm::dot(p, b);
    return z + std::max(std::abs(x) / tan_x, std::abs(y) / tan_y);
  }
  glm::dvec3 r, u, b;  // the camera's right, up and back
  double tan_x = 0, tan_y = 0;
};

// Looks at the centre of the box [lo, hi] from the current direction, from the nearest
// distance at which all eight corners of the box lie inside the view frustum with a margin of
// `margin` (a fraction of the half-extent of the screen) on every side; also sets the scene
// sphere (near/far planes) and the zoom clamp from the box. aspect = width / height.
inline void frame_bounds(OrbitCamera& c, const glm::dvec3& lo, const glm::dvec3& hi, double aspect,
                         double margin = 0.1) {
  const glm::dvec3 center = 0.5 * (lo + hi);
  double radius = 0.5 * glm::length(hi - lo);
  if (!(radius > 0) || !std::isfinite(radius)) radius = 1.0;
  const FrustumFit fit(c, aspect, margin);
  double d = 0.0;
  const glm::dvec3 half = 0.5 * (hi - lo);
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? half.x : -half.x, (k & 2) ? half.y : -half.y,
                            (k & 4) ? half.z : -half.z);
    d = std::max(d, fit.distance(corner));
  }
  if (!(d > 0) || !std::isfinite(d)) d = radius / std::sin(0.5 * c.fov_y);
  c.target = center;
  c.scene_center = center;
  c.scene_radius = radius;
  c.distance = d;
  c.min_distance = 0.01 * radius;
  c.max_distance = std::max(100.0 * d, 10.0 * radius);
}

// frame_bounds, then moves in as far as the actual points allow: the nearest distance at
// which every one of the `count` points (xyz doubles) is inside the shrunk frustum, still
// looking at the centre of [lo, hi]. Tighter than the box for shapes that fill little of their
// box in projection (a knot seen at an angle); O(count).
inline void frame_points(OrbitCamera& c, const glm::dvec3& lo, const glm::dvec3& hi, double aspect,
                         const double* xyz, std::size_t count, double margin = 0.1) {
  frame_bounds(c, lo, hi, aspect, margin);
  if (count == 0 || !xyz) return;
  const FrustumFit fit(c, aspect, margin);
  double d = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    d = std::max(d, fit.distance(glm::dvec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]) - c.target));
  if (d > 0 && std::isfinite(d)) c.distance = std::clamp(d, c.min_distance, c.distance);
}

// The default 3/4 view, framed on [lo, hi].
// Frames the box [lo, hi] (a picked face, a violation) as frame_bounds does, but keeps the
// scene's sphere (near and far planes: the rest of the model is still drawn) and the zoom
// clamp, the distance clamped into it.
inline void look_at_box(OrbitCamera& c, const glm::dvec3& lo, const glm::dvec3& hi, double aspect) {
  const glm::dvec3 centre = c.scene_center;
  const double radius = c.scene_radius, dmin = c.min_distance, dmax = c.max_distance;
  frame_bounds(c, lo, hi, aspect);
  c.scene_center = centre;
  c.scene_radius = radius;
  c.min_distance = dmin;
  c.max_distance = dmax;
  c.distance = std::clamp(c.distance, dmin, dmax);
  clamp_target(c);
}

// The turntable is kept or free orbit stays on (its basis becomes the default view's).
inline void reset_camera(OrbitCamera& c, const glm::dvec3& lo, const glm::dvec3& hi, double aspect) {
  const bool was_free = c.free_orbit;
  c.free_orbit = false;
  c.yaw = kDefaultYaw;
  c.pitch = kDefaultPitch;
  set_free_orbit(c, was_free);
  frame_bounds(c, lo, hi, aspect);
}

}  // namespace silclip
