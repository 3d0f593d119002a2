// silclip — Gilbert's nearest-point iteration (see gilbert_closest_point.h).
#include "geom/gilbert_closest_point.h"

#include <cmath>

namespace silclip {

namespace {

inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Nearest point to the origin of the affine hull of q[0..k] (k+1 points, k <= 3), written as
// barycentric weights lambda. False when the face is degenerate (its Gram matrix singular
// relative to its size) or the nearest point falls outside the face (a weight < 0).
bool project_face(const double (*q)[3], int k, double lambda[4]) {
  if (k == 0) {
    lambda[0] = 1;
    return true;
  }
  // x = q0 + sum_j mu_j (q_j − q0); normal equations A mu = −b.
  double e[3][3], A[3][3], b[3];
  for (int j = 0; j < k; ++j)
    for (int c = 0; c < 3; ++c) e[j][c] = q[j + 1][c] - q[0][c];
  double scale = 0;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) A[i][j] = dot(e[i], e[j]);
    b[i] = -dot(e[i], q[0]);
    scale = std::fmax(scale, A[i][i]);
  }
  if (!(scale > 0)) return false;
  // Gaussian elimination with partial pivoting; a pivot below 1e-13 of the scale is a
  // degenerate face (collinear or coplanar points), which the smaller faces cover.
  int n = k;
  double M[3][4];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) M[i][j] = A[i][j];
    M[i][n] = b[i];
  }
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(M[r][c]) > std::fabs(M[p][c])) p = r;
    if (std::fabs(M[p][c]) <= 1e-13 * scale) return false;
    if (p != c)
      for (int j = 0; j <= n; ++j) std::swap(M[p][j], M[c][j]);
    for (int r = c + 1; r < n; ++r) {
      const double f = M[r][c] / M[c][c];
      for (int j = c; j <= n; ++j) M[r][j] -= f * M[c][j];
    }
  }
  double mu[3];
  for (int r = n - 1; r >= 0; --r) {
    double s = M[r][n];
    for (int j = r + 1; j < n; ++j) s -= M[r][j] * mu[j];
    mu[r] = s / M[r][r];
  }
  double l0 = 1;
  for (int j = 0; j < k; ++j) {
    if (mu[j] < 0) return false;
    lambda[j + 1] = mu[j];
    l0 -= mu[j];
  }
  if (l0 < 0) return false;
  lambda[0] = l0;
  return true;
}

// Replaces the simplex by the smallest face holding its nearest point; returns that point.
void reduce_simplex(double (*s)[3], std::size_t* ids, int& size, double x[3]) {
  double best = INFINITY;
  int best_mask = 1;
  double best_lambda[4] = {1, 0, 0, 0};
  for (int mask = 1; mask < (1 << size); ++mask) {
    double q[4][3];
    int k = 0, idx[4];
    for (int i = 0; i < size; ++i)
      if (mask & (1 << i)) {
        for (int c = 0; c < 3; ++c) q[k][c] = s[i][c];
        idx[k++] = i;
      }
    double lambda[4];
    if (!project_face(q, k - 1, lambda)) continue;
    double p[3] = {0, 0, 0};
    for (int j = 0; j < k; ++j)
      for (int c = 0; c < 3; ++c) p[c] += lambda[j] * q[j][c];
    const double d = dot(p, p);
    // Prefer the smaller face on ties (a vertex over an edge through it).
    if (d < best * (1 - 1e-15)) {
      best = d;
      best_mask = mask;
      for (int j = 0; j < 4; ++j) best_lambda[j] = j < k ? lambda[j] : 0;
      (void)idx;
    }
  }
  double ns[4][3];
  std::size_t nid[4];
  int k = 0;
  x[0] = x[1] = x[2] = 0;
  for (int i = 0; i < size; ++i)
    if (best_mask & (1 << i)) {
      for (int c = 0; c < 3; ++c) {
        ns[k][c] = s[i][c];
        x[c] += best_lambda[k] * s[i][c];
      }
      nid[k++] = ids[i];
    }
  for (int i = 0; i < k; ++i) {
    for (int c = 0; c < 3; ++c) s[i][c] = ns[i][c];
    ids[i] = nid[i];
  }
  size = k;
}

}  // namespace

GilbertResult gilbert_closest_point(const double* points, std::size_t count, std::size_t start, int max_iterations,
                                    double tolerance) {
  GilbertResult r;
  if (count == 0) return r;
  if (start >= count) start = 0;
  double s[4][3];
  std::size_t ids[4];
  int size = 1;
  for (int c = 0; c < 3; ++c) s[0][c] = points[3 * start + c];
  ids[0] = start;
  double scale = dot(s[0], s[0]);
  for (std::size_t i = 0; i < count; ++i) scale = std::fmax(scale, dot(points + 3 * i, points + 3 * i));
  double x[3];
  for (int c = 0; c < 3; ++c) x[c] = s[0][c];
  for (r.iterations = 0; r.iterations < max_iterations; ++r.iterations) {
    const double xx = dot(x, x);
    if (xx <= 1e-24 * scale) {
      r.origin_inside = true;
      break;
    }
    std::size_t w = 0;
    double wmin = INFINITY;
    for (std::size_t i = 0; i < count; ++i) {
      const double d = dot(x, points + 3 * i);
      if (d < wmin) wmin = d, w = i;
    }
    if (xx - wmin <= tolerance * xx) {
      r.converged = true;
      break;
    }
    bool cycling = false;
    for (int i = 0; i < size; ++i) cycling |= ids[i] == w;
    if (cycling || size == 4) break;  // a full simplex whose face did not shrink: rounding
    for (int c = 0; c < 3; ++c) s[size][c] = points[3 * w + c];
    ids[size++] = w;
    reduce_simplex(s, ids, size, x);
    if (size == 4) {
      // All four weights positive: the origin is inside the tetrahedron.
      r.origin_inside = true;
      break;
    }
  }
  for (int c = 0; c < 3; ++c) r.x[c] = x[c];
  return r;
}

}  // namespace silclip
