// silclip — the viewer's camera as `silclip render` flags: the view string the Viewport panel
// copies and pastes back (header-only, GL-free: the camera tests use it without silclip_render).
//
// Format (exactly the flags of app/cmd_render.cpp, so the string pasted after
// `silclip render MODEL` reproduces the viewport's picture):
//   --eye x,y,z --target x,y,z --fov DEG [--up x,y,z] [--size WxH] [--mode M] [--faces N]
// Coordinates and the field of view are printed with %.17g, so they read back to the same
// doubles. --up is written only in free orbit (the turntable's up is the one render derives
// from +Y). Parsing also takes the whole command line a person may paste — `silclip`,
// `render`, the model (a word not starting with '-'), `-o FILE`, `--output FILE`, `--json` and
// `--vertex-normals`, `--close-holes`, `--split-vertices`, `--texture F`, `--texels T`,
// `--max-loop L`, `--frames K` are skipped — and refuses anything else with one line that says why.
#pragma once
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "render/orbit_camera.h"

namespace silclip {

struct ViewFlags {
  glm::dvec3 eye{0.0, 0.0, 3.0}, target{0.0};
  double fov_deg = 40.0;
  bool has_up = false;
  glm::dvec3 up{0.0, 1.0, 0.0};
  int width = 0, height = 0;  // 0: not given
  std::string mode;           // "": not given
  long long faces = -1;       // -1: not given
};

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

// The flags of camera c for a picture of width x height (0: no --size), with --mode and
// --faces when given (mode "" / faces < 0: left out).
inline ViewFlags view_flags_of(const OrbitCamera& c, int width, int height, const std::string& mode = {},
                               long long faces = -1) {
  ViewFlags f;
  f.eye = camera_eye(c);
  f.target = c.target;
  f.fov_deg = c.fov_y / kRadiansPerDegree;
  f.has_up = c.free_orbit;
  f.up = camera_up(c);
  f.width = width, f.height = height;
  f.mode = mode;
  f.faces = faces;
  return f;
}

inline std::string format_view_flags(const ViewFlags& f) {
  char buf[512];
  std::string s;
  std::snprintf(buf, sizeof buf, "--eye %.17g,%.17g,%.17g --target %.17g,%.17g,%.17g --fov %.17g", f.eye.x, f.eye.y,
                f.eye.z, f.target.x, f.target.y, f.target.z, f.fov_deg);
  s = buf;
  if (f.has_up) {
    std::snprintf(buf, sizeof buf, " --up %.17g,%.17g,%.17g", f.up.x, f.up.y, f.up.z);
    s += buf;
  }
  if (f.width > 0 && f.height > 0) s += " --size " + std::to_string(f.width) + "x" + std::to_string(f.height);
  if (!f.mode.empty()) s += " --mode " + f.mode;
  if (f.faces >= 0) s += " --faces " + std::to_string(f.faces);
  return s;
}

namespace view_flags_detail {
inline bool parse_double(const std::string& t, double* out) {
  if (t.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (errno != 0 || end != t.c_str() + t.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}
inline bool parse_vec3(const std::string& t, glm::dvec3* out) {
  std::size_t a = t.find(','), b = a == std::string::npos ? a : t.find(',', a + 1);
  if (b == std::string::npos || t.find(',', b + 1) != std::string::npos) return false;
  double x = 0, y = 0, z = 0;
  if (!parse_double(t.substr(0, a), &x) || !parse_double(t.substr(a + 1, b - a - 1), &y) ||
      !parse_double(t.substr(b + 1), &z))
    return false;
  *out = {x, y, z};
  return true;
}
}  // namespace view_flags_detail

// Reads a view string into *out; false with *why (one line) when it does not parse.
inline bool parse_view_flags(const std::string& text, ViewFlags* out, std::string* why) {
  using namespace view_flags_detail;
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  ViewFlags f;
  bool eye = false, target = false;
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (text.size() > 4096) return fail("a view string is at most 4096 characters");
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string& t = w[i];
    const bool has_value = i + 1 < w.size();
    const std::string v = has_value ? w[i + 1] : std::string();
    if (t == "--eye" || t == "--target" || t == "--up") {
      glm::dvec3 p;
      if (!has_value || !parse_vec3(v, &p)) return fail(t + " expects x,y,z (three finite numbers), got '" + v + "'");
      (t == "--eye" ? f.eye : t == "--target" ? f.target : f.up) = p;
      (t == "--eye" ? eye : t == "--target" ? target : f.has_up) = true;
      ++i;
    } else if (t == "--fov") {
      if (!has_value || !parse_double(v, &f.fov_deg) || f.fov_deg < 1.0 || f.fov_deg > 170.0)
        return fail("--fov expects degrees between 1 and 170, got '" + v + "'");
      ++i;
    } else if (t == "--size") {
      int x = 0, y = 0;
      char sep = 0, extra = 0;
      if (!has_value || std::sscanf(v.c_str(), "%d%c%d%c", &x, &sep, &y, &extra) != 3 || (sep != 'x' && sep != 'X') ||
          x < 16 || y < 16 || x > 16384 || y > 16384)
        return fail("--size expects WxH between 16x16 and 16384x16384, got '" + v + "'");
      f.width = x, f.height = y;
      ++i;
    } else if (t == "--mode") {
      static const char* const kModes[] = {"original", "coarse", "clipped", "clipped-aa", "stencil", "contours"};
      bool known = false;
      for (const char* m : kModes) known = known || v == m;
      if (!known) return fail("--mode is one of original, coarse, clipped, clipped-aa, stencil, contours; got '" + v + "'");
      f.mode = v;
      ++i;
    } else if (t == "--faces") {
      double n = 0;
      if (!has_value || !parse_double(v, &n) || n != std::floor(n) || n < 4 || n > 1e9)
        return fail("--faces expects a whole number of at least 4, got '" + v + "'");
      f.faces = static_cast<long long>(n);
      ++i;
    } else if (t == "-o" || t == "--output" || t == "--texture" || t == "--texels" || t == "--max-loop" ||
               t == "--frames") {
      ++i;  // render's other options and their values: not part of the view
    } else if (t == "--json" || t == "--vertex-normals" || t == "--close-holes" || t == "--split-vertices") {
    } else if (t.rfind("-", 0) == 0) {
      return fail("'" + t + "' is not a view flag (--eye, --target, --fov, --up, --size, --mode, --faces)");
    }  // else a word of the command line (silclip, render, the model): skipped
  }
  if (!eye) return fail("a view needs --eye x,y,z (paste what the Copy button gives)");
  if (!target) return fail("a view needs --target x,y,z (paste what the Copy button gives)");
  const double d = glm::length(f.eye - f.target);
  if (!(d > 0) || !std::isfinite(d)) return fail("--eye and --target must differ");
  if (f.has_up) {
    const glm::dvec3 b = (f.eye - f.target) / d;
    const glm::dvec3 u = f.up - glm::dot(f.up, b) * b;
    if (!(glm::length(u) > 1e-9 * glm::length(f.up)) || !(glm::length(f.up) > 0))
      return fail("--up must not be zero or along the view direction");
  }
  *out = f;
  return true;
}

// Puts view f on camera c (eye, target, field of view; --up switches to free orbit with that
// roll; a turntable camera looking straight up or down, past ±max_pitch, goes to free orbit
// too, so the picture is the same). Refuses (false, *why, c unchanged) an eye beyond the zoom's
// range or a target the pan could not reach (clamp_target): a view of some other model.
inline bool apply_view_flags(OrbitCamera& c, const ViewFlags& f, std::string* why) {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  const double d = glm::length(f.eye - f.target);
  char buf[256];
  if (!(d >= c.min_distance * 0.999999) || !(d <= c.max_distance * 1.000001)) {
    std::snprintf(buf, sizeof buf, "the eye is %.6g from the target; this model's zoom allows %.6g to %.6g", d,
                  c.min_distance, c.max_distance);
    return fail(buf);
  }
  if (glm::length(f.target - c.scene_center) > kPanReach * c.scene_radius * 1.000001) {
    std::snprintf(buf, sizeof buf, "the target is %.6g from this model's centre, farther than %.6g (its radius %.6g times %g)",
                  glm::length(f.target - c.scene_center), kPanReach * c.scene_radius, c.scene_radius, kPanReach);
    return fail(buf);
  }
  OrbitCamera n = c;
  n.target = f.target;
  n.distance = d;
  n.fov_y = f.fov_deg * kRadiansPerDegree;
  const glm::dvec3 back = (f.eye - f.target) / d;
  const bool pole = std::abs(std::asin(std::clamp(back.y, -1.0, 1.0))) > n.max_pitch;
  if (f.has_up || pole) {
    n.free_orbit = true;
    n.free_back = back;
    // Without --up, render's own: +Y, or +Z looking straight along Y.
    n.free_up = f.has_up ? f.up
              : glm::length(glm::cross(back, glm::dvec3(0, 1, 0))) < 1e-6 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    orthonormalize_free(n);
  } else {
    n.free_orbit = false;
    set_turntable_from_back(n, back);
  }
  c = n;
  return true;
}

}  // namespace silclip
