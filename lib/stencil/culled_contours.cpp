#include "stencil/culled_contours.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace silclip {

namespace {

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void normalise(double v[3]) {
  const double n = std::sqrt(dot3(v, v));
  if (n > 0)
    for (int k = 0; k < 3; ++k) v[k] /= n;
}

struct Picture {
  double x, y, z;
};

Picture project(const ScreenView& v, const double p[3]) {
  const double d[3] = {p[0] - v.eye[0], p[1] - v.eye[1], p[2] - v.eye[2]};
  const double z = dot3(d, v.forward);
  return {dot3(d, v.right) / (z * v.tan_half_x), dot3(d, v.up) / (z * v.tan_half_y), z};
}

void unproject(const ScreenView& v, double qx, double qy, double z, double out[3]) {
  for (int k = 0; k < 3; ++k)
    out[k] = v.eye[k] + z * (v.forward[k] + qx * v.tan_half_x * v.right[k] + qy * v.tan_half_y * v.up[k]);
}

// Position along the boundary of the square |q|∞ = g, counter-clockwise from its corner (g, −g),
// of the point where the ray from the centre through q meets it; in [0, 8g).
double square_parameter(double qx, double qy, double g) {
  const double m = std::max(std::fabs(qx), std::fabs(qy));
  const double x = qx * g / m, y = qy * g / m;
  if (std::fabs(qx) >= std::fabs(qy)) {
    if (qx > 0) return y + g;            // right side, going up
    return 4 * g + (g - y);              // left side, going down
  }
  if (qy > 0) return 2 * g + (g - x);    // top, going left
  return std::fmod(6 * g + (x + g), 8 * g);  // bottom, going right
}

void square_point(double s, double g, double* qx, double* qy) {
  if (s < 2 * g) *qx = g, *qy = s - g;
  else if (s < 4 * g) *qx = g - (s - 2 * g), *qy = g;
  else if (s < 6 * g) *qx = -g, *qy = g - (s - 4 * g);
  else *qx = -g + (s - 6 * g), *qy = -g;
}

}  // namespace

ScreenView make_screen_view(const double eye[3], const double target[3], const double up[3], double fov_y_deg,
                            double aspect, double near_distance, double margin_px, int height_px) {
  ScreenView v;
  for (int k = 0; k < 3; ++k) v.eye[k] = eye[k], v.forward[k] = target[k] - eye[k];
  normalise(v.forward);
  v.right[0] = v.forward[1] * up[2] - v.forward[2] * up[1];
  v.right[1] = v.forward[2] * up[0] - v.forward[0] * up[2];
  v.right[2] = v.forward[0] * up[1] - v.forward[1] * up[0];
  normalise(v.right);
  v.up[0] = v.right[1] * v.forward[2] - v.right[2] * v.forward[1];
  v.up[1] = v.right[2] * v.forward[0] - v.right[0] * v.forward[2];
  v.up[2] = v.right[0] * v.forward[1] - v.right[1] * v.forward[0];
  const double t = std::tan(0.5 * fov_y_deg * 3.14159265358979323846 / 180.0);
  const double grow = height_px > 0 ? 1.0 + 2.0 * margin_px / height_px : 1.0;
  v.tan_half_y = t * grow;
  v.tan_half_x = t * aspect * (height_px > 0 ? 1.0 + 2.0 * margin_px / (aspect * height_px) : 1.0);
  v.near_distance = near_distance;
  return v;
}

bool projected_winding(const Contours& loops, const double* positions, const ScreenView& view, const double q[2],
                       double tolerance, int* winding) {
  int w = 0;
  for (std::size_t l = 0; l < loops.loops(); ++l) {
    const std::uint32_t b = loops.loop_start[l], e = loops.loop_start[l + 1];
    for (std::uint32_t i = b; i < e; ++i) {
      const Picture p = project(view, positions + 3 * std::size_t{loops.vertices[i]});
      const Picture r = project(view, positions + 3 * std::size_t{loops.vertices[i + 1 < e ? i + 1 : b]});
      const double ex = r.x - p.x, ey = r.y - p.y;
      const double cross = ex * (q[1] - p.y) - ey * (q[0] - p.x);
      // Distance from q to the segment: too near decides nothing.
      const double len2 = ex * ex + ey * ey;
      double t = len2 > 0 ? ((q[0] - p.x) * ex + (q[1] - p.y) * ey) / len2 : 0;
      t = std::min(1.0, std::max(0.0, t));
      const double dx = p.x + t * ex - q[0], dy = p.y + t * ey - q[1];
      if (dx * dx + dy * dy <= tolerance * tolerance) return false;
      if (p.y <= q[1]) {
        if (r.y > q[1] && cross > 0) ++w;
      } else if (r.y <= q[1] && cross < 0) {
        --w;
      }
    }
  }
  *winding = w;
  return true;
}

CulledContours close_culled_contours(const std::uint64_t* edges, std::size_t count, const double* positions,
                                     const ScreenView& view, const ReferenceWinding& reference) {
  CulledContours out;
  // Local ids: the silhouette's vertices in order of first appearance.
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  local.reserve(2 * count);
  std::vector<std::uint64_t> local_edges(count);
  std::vector<int> excess;  // outgoing − incoming per local vertex
  auto id_of = [&](std::uint32_t v) {
    const auto [it, fresh] = local.try_emplace(v, static_cast<std::uint32_t>(out.mesh_vertex.size()));
    if (fresh) {
      out.mesh_vertex.push_back(v);
      out.positions.insert(out.positions.end(), positions + 3 * std::size_t{v}, positions + 3 * std::size_t{v} + 3);
      excess.push_back(0);
    }
    return it->second;
  };
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t a = id_of(static_cast<std::uint32_t>(edges[i])), b = id_of(static_cast<std::uint32_t>(edges[i] >> 32));
    ++excess[a], --excess[b];
    local_edges[i] = std::uint64_t{a} | (std::uint64_t{b} << 32);
  }
  out.silhouette_vertices = out.mesh_vertex.size();

  // Every vertex beyond the near plane (the fans are 3D triangles that must not be clipped).
  const double near_limit = std::max(0.0, view.near_distance) * (1.0 + 1e-9);
  std::vector<Picture> pic(out.silhouette_vertices);
  for (std::size_t v = 0; v < out.silhouette_vertices; ++v) {
    pic[v] = project(view, &out.positions[3 * v]);
    if (!(pic[v].z > near_limit) || !std::isfinite(pic[v].x) || !std::isfinite(pic[v].y)) {
      out.why = "a silhouette vertex lies before the near plane";
      return out;
    }
  }

  // The chains' ends (incoming excess) and starts (outgoing excess), with multiplicity.
  struct End {
    double angle;
    std::uint32_t id;
  };
  std::vector<End> ends, starts;
  double guard = 2.0;
  for (std::uint32_t v = 0; v < out.silhouette_vertices; ++v) {
    if (excess[v] == 0) continue;
    const double m = std::max(std::fabs(pic[v].x), std::fabs(pic[v].y));
    if (!(m >= 1.0 - 1e-6)) {
      out.why = "a contour breaks off on screen";
      return out;
    }
    guard = std::max(guard, 1.01 * m);
    const End e{std::atan2(pic[v].y, pic[v].x), v};
    for (int k = 0; k < std::abs(excess[v]); ++k) (excess[v] < 0 ? ends : starts).push_back(e);
  }
  out.open_ends = ends.size();
  auto by_angle = [](const End& a, const End& b) { return a.angle < b.angle || (a.angle == b.angle && a.id < b.id); };
  std::sort(ends.begin(), ends.end(), by_angle);
  std::sort(starts.begin(), starts.end(), by_angle);

  // Closing paths: y → its guard point → the square's corners passed → x's guard point → x.
  auto add_point = [&](double qx, double qy, double z) {
    double p[3];
    unproject(view, qx, qy, z, p);
    out.positions.insert(out.positions.end(), p, p + 3);
    return static_cast<std::uint32_t>(out.positions.size() / 3 - 1);
  };
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const Picture& y = pic[ends[i].id];
    const Picture& x = pic[starts[i].id];
    const double sy = square_parameter(y.x, y.y, guard), sx = square_parameter(x.x, x.y, guard);
    double delta = sx - sy;
    if (delta < 0) delta += 8 * guard;
    std::uint32_t prev = ends[i].id;
    auto link = [&](std::uint32_t next) {
      local_edges.push_back(std::uint64_t{prev} | (std::uint64_t{next} << 32));
      prev = next;
    };
    const double my = std::max(std::fabs(y.x), std::fabs(y.y));
    link(add_point(y.x * guard / my, y.y * guard / my, y.z));
    // The corners in walking order.
    std::vector<std::pair<double, int>> corners;
    for (int c = 0; c < 4; ++c) {
      double along = 2.0 * guard * c - sy;
      if (along <= 0) along += 8 * guard;
      if (along < delta) corners.emplace_back(along, c);
    }
    std::sort(corners.begin(), corners.end());
    for (const auto& [along, c] : corners) {
      double qx, qy;
      square_point(2.0 * guard * c, guard, &qx, &qy);
      link(add_point(qx, qy, y.z + (x.z - y.z) * (along / delta)));
    }
    const double mx = std::max(std::fabs(x.x), std::fabs(x.y));
    link(add_point(x.x * guard / mx, x.y * guard / mx, x.z));
    link(starts[i].id);
  }
  try {
    out.loops = build_contours(local_edges.data(), local_edges.size());
  } catch (const std::invalid_argument& e) {
    out.why = std::string("the closed contours do not close: ") + e.what();
    return out;
  }

  // k at the first line of sight that decides it.
  static const double kCandidates[][2] = {{0.0, 0.0},     {0.31, -0.17}, {-0.43, 0.29}, {0.12, 0.61},
                                          {-0.58, -0.52}, {0.7, 0.1},    {-0.2, -0.77}, {0.53, 0.44}};
  for (const auto& q : kCandidates) {
    int closed = 0, truth = 0;
    if (!projected_winding(out.loops, out.positions.data(), view, q, 1e-9, &closed)) continue;
    double dir[3];
    for (int k = 0; k < 3; ++k)
      dir[k] = view.forward[k] + q[0] * view.tan_half_x * view.right[k] + q[1] * view.tan_half_y * view.up[k];
    if (!reference(view.eye, dir, &truth)) continue;
    out.winding_offset = truth - closed;
    out.ok = true;
    return out;
  }
  out.why = "no line of sight decides the winding";
  return out;
}

void append_winding_offset(Fans& fans, const ScreenView& view, int k, double depth, const double origin[3]) {
  if (k == 0) return;
  double p[3][3];
  unproject(view, -1.5, -1.5, depth, p[0]);
  unproject(view, 4.5, -1.5, depth, p[1]);
  unproject(view, -1.5, 4.5, depth, p[2]);
  if (k < 0)
    for (int c = 0; c < 3; ++c) std::swap(p[1][c], p[2][c]);
  for (int i = 0; i < std::abs(k); ++i)
    for (const auto& corner : p)
      for (int c = 0; c < 3; ++c) fans.triangles.push_back(static_cast<float>(corner[c] - origin[c]));
  fans.loop_first_triangle.push_back(static_cast<std::uint32_t>(fans.triangle_count()));
  for (int c = 0; c < 3; ++c) fans.centroids.push_back(view.eye[c] + depth * view.forward[c]);
}

}  // namespace silclip
