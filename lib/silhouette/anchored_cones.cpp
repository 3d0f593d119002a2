// silclip — anchored cones of a face cluster (see anchored_cones.h for the guarantees).
#include "silhouette/anchored_cones.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geom/gilbert_closest_point.h"
#include "geom/linear_program3.h"

namespace silclip {

namespace {

constexpr double kU = 5.9604644775390625e-8;            // 2^-24, float unit roundoff
constexpr double kGamma4 = 4 * kU / (1 - 4 * kU);
constexpr double kC = 4 * (kU + kGamma4);                 // see anchored_cones.h, step 1
constexpr double kAngleMargin = 1e-5;                     // μ, step 2
constexpr double kCosSlack = 2e-6;                        // step 3
constexpr double kThetaCap = M_PI / 2 - 1e-4;

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

struct Cluster {
  std::size_t n = 0;
  std::vector<double> m;     // plane normals as double (exactly the float values), 3 per face
  std::vector<double> d;     // offsets
  std::vector<double> unit;  // unit normals
  std::vector<double> foot;  // a point exactly on each float plane (near the face), 3 per face
  double centroid[3] = {0, 0, 0};
  double half_extent = 0;    // |c_f − centroid|_inf max
};

inline double plane_value(const Cluster& c, std::size_t f, const double* p) {
  return c.m[3 * f] * p[0] + c.m[3 * f + 1] * p[1] + c.m[3 * f + 2] * p[2] + c.d[f];
}

// The anchor of one cone: minimises s·n·o over { o : s·g_f(o) >= 0 for all f } (s = ±1),
// exactly feasible in double on return; false when it cannot be made so.
bool solve_anchor(const Cluster& c, const double n[3], double s, double sin_theta, double o[3], int& rounds) {
  // A feasible point on the axis through the centroid: s·g_f(m + t s n) = s g_f(m) + t m_f·n.
  double t0 = 0;
  for (std::size_t f = 0; f < c.n; ++f) {
    const double mn = dot3(&c.m[3 * f], n);  // >= |m_f| sin θ > 0
    t0 = std::max(t0, -s * plane_value(c, f, c.centroid) / mn);
  }
  // The box about the centroid holds that point and the cluster; never zero (one-face clusters).
  double scale = 0;
  for (std::size_t f = 0; f < c.n; ++f)
    for (int k = 0; k < 3; ++k) scale = std::max(scale, std::fabs(c.foot[3 * f + k]));
  const double h = std::max({2.0 * t0, 2.0 * c.half_extent, 1e-3 * scale, 1e-30}) * 1.001;
  const double obj[3] = {s * n[0], s * n[1], s * n[2]};

  // Constraint generation over linear_program3 (at most 256 planes per solve): start with the
  // most tilted faces (they bound the apex), add the most violated ones until none is.
  std::vector<std::uint32_t> work;
  {
    std::vector<std::pair<double, std::uint32_t>> tilt(c.n);
    for (std::size_t f = 0; f < c.n; ++f) tilt[f] = {dot3(&c.unit[3 * f], n), static_cast<std::uint32_t>(f)};
    const std::size_t k = std::min<std::size_t>(24, c.n);
    std::partial_sort(tilt.begin(), tilt.begin() + k, tilt.end());
    for (std::size_t i = 0; i < k; ++i) work.push_back(tilt[i].second);
  }
  std::vector<double> normals, points;
  std::vector<unsigned char> tight;
  double v[3] = {c.centroid[0] + t0 * s * n[0], c.centroid[1] + t0 * s * n[1], c.centroid[2] + t0 * s * n[2]};
  bool solved = false;
  for (rounds = 1; rounds <= 40; ++rounds) {
    normals.resize(3 * work.size());
    points.resize(3 * work.size());
    tight.assign(work.size(), 0);
    for (std::size_t i = 0; i < work.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        normals[3 * i + k] = s * c.m[3 * work[i] + k];
        points[3 * i + k] = c.foot[3 * work[i] + k];
      }
    double x[3];
    const LinearProgram3Status st = linear_program3(static_cast<int>(work.size()), normals.data(), points.data(), obj,
                                                    c.centroid, h, x, tight.data());
    if (st != LinearProgram3Status::Optimal && st != LinearProgram3Status::BoxLimited) break;
    std::vector<std::pair<double, std::uint32_t>> violated;
    for (std::size_t f = 0; f < c.n; ++f) {
      const double g = s * plane_value(c, f, x) / std::sqrt(dot3(&c.m[3 * f], &c.m[3 * f]));
      if (g < -1e-10 * h) violated.push_back({g, static_cast<std::uint32_t>(f)});
    }
    for (int k = 0; k < 3; ++k) v[k] = x[k];
    if (violated.empty()) {
      solved = true;
      break;
    }
    const std::size_t add = std::min<std::size_t>(16, violated.size());
    std::partial_sort(violated.begin(), violated.begin() + add, violated.end());
    if (work.size() + add > static_cast<std::size_t>(kLinearProgram3MaxConstraints)) {
      std::vector<std::uint32_t> kept;
      for (std::size_t i = 0; i < work.size(); ++i)
        if (tight[i]) kept.push_back(work[i]);
      work.swap(kept);
      if (work.size() + add > static_cast<std::size_t>(kLinearProgram3MaxConstraints)) break;
    }
    for (std::size_t i = 0; i < add; ++i) work.push_back(violated[i].second);
  }
  (void)solved;  // an unfinished LP still gives a point; the push below makes it feasible
  // Push along s·n until every plane holds in double (exact feasibility up to double rounding,
  // which the margin of step 1 absorbs as V).
  double push = 0;
  for (std::size_t f = 0; f < c.n; ++f)
    push = std::max(push, -s * plane_value(c, f, v) / dot3(&c.m[3 * f], n));
  for (int k = 0; k < 3; ++k) v[k] += push * s * n[k];
  // Step 1 of the guarantee.
  double V = 0, D = 0;
  for (std::size_t f = 0; f < c.n; ++f) {
    V = std::max(V, -s * plane_value(c, f, v));
    D = std::max(D, std::fabs(c.d[f]));
  }
  if (!(sin_theta > 2 * kC)) return false;
  const double t = 2 * (V + kC * (std::sqrt(dot3(v, v)) + D)) / (sin_theta - kC);
  // |o + t n| <= |o| + t: the t term of the bound, covered by the denominator.
  for (int k = 0; k < 3; ++k) o[k] = v[k] + t * s * n[k];
  return std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2]);
}

}  // namespace

AnchoredCones compute_anchored_cones(const float* planes, const double* centroids, const std::uint32_t* faces,
                                     std::size_t count, const double* hint_axis) {
  AnchoredCones r;
  if (count == 0) return r;
  Cluster c;
  c.n = count;
  c.m.resize(3 * count);
  c.d.resize(count);
  c.unit.resize(3 * count);
  c.foot.resize(3 * count);
  for (std::size_t i = 0; i < count; ++i) {
    const float* pl = planes + 4 * faces[i];
    const double* cf = centroids + 3 * faces[i];
    double len2 = 0;
    for (int k = 0; k < 3; ++k) {
      c.m[3 * i + k] = pl[k];
      len2 += c.m[3 * i + k] * c.m[3 * i + k];
      c.centroid[k] += cf[k] / static_cast<double>(count);
    }
    c.d[i] = pl[3];
    if (!(len2 > 0)) return r;  // a degenerate face: never front-facing, so no front cone
    const double len = std::sqrt(len2);
    const double g = (c.m[3 * i] * cf[0] + c.m[3 * i + 1] * cf[1] + c.m[3 * i + 2] * cf[2] + c.d[i]) / len2;
    for (int k = 0; k < 3; ++k) {
      c.unit[3 * i + k] = c.m[3 * i + k] / len;
      c.foot[3 * i + k] = cf[k] - g * c.m[3 * i + k];
    }
  }
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k)
      c.half_extent = std::max(c.half_extent, std::fabs(centroids[3 * faces[i] + k] - c.centroid[k]));

  // The axis: Gilbert's nearest point of conv(unit normals), started at the normal nearest the hint.
  std::size_t start = 0;
  if (hint_axis) {
    double best = -2;
    for (std::size_t i = 0; i < count; ++i) {
      const double d = dot3(&c.unit[3 * i], hint_axis);
      if (d > best) best = d, start = i;
    }
  }
  auto min_dot = [&](const double* axis) {
    double m = 1;
    for (std::size_t i = 0; i < count; ++i) m = std::min(m, dot3(&c.unit[3 * i], axis));
    return m;
  };
  const GilbertResult g = gilbert_closest_point(c.unit.data(), count, start);
  double axis[3] = {0, 0, 0}, cos_alpha = -1;
  if (!g.origin_inside) {
    const double len = std::sqrt(dot3(g.x, g.x));
    for (int k = 0; k < 3; ++k) axis[k] = g.x[k] / len;
    cos_alpha = min_dot(axis);  // θ from the final axis, over every face
  }
  if (hint_axis) {
    const double ch = min_dot(hint_axis);
    if (ch > cos_alpha) {
      cos_alpha = ch;
      for (int k = 0; k < 3; ++k) axis[k] = hint_axis[k];
      r.gilbert_axis = false;
    }
  }
  if (!(cos_alpha > 0)) return r;  // some normal at 90° or more from every axis tried
  // θ = 90° − α, so sin θ = cos α.
  double theta = std::min(std::asin(std::min(1.0, cos_alpha)), kThetaCap);
  const double theta1 = theta - kAngleMargin;
  if (!(theta1 > 0)) return r;
  const double cos_stored = std::cos(theta1) + kCosSlack;
  if (!(cos_stored < 1)) return r;
  const double sin_theta = std::sin(theta);
  int rf = 0, rb = 0;
  if (!solve_anchor(c, axis, +1, sin_theta, r.front_apex, rf)) return r;
  if (!solve_anchor(c, axis, -1, sin_theta, r.back_apex, rb)) return r;
  r.lp_rounds = rf + rb;
  for (int k = 0; k < 3; ++k) r.axis[k] = axis[k];
  r.theta = theta;
  r.theta_stored = std::acos(cos_stored);
  r.valid = true;
  return r;
}

}  // namespace silclip
