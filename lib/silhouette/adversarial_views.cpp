// silclip — adversarial eye points (see adversarial_views.h).
#include "silhouette/adversarial_views.h"

#include <cmath>
#include <random>

namespace silclip {

namespace {

void orthonormal(const double n[3], double u[3], double v[3]) {
  const double a[3] = {std::fabs(n[0]) < 0.6 ? 1.0 : 0.0, std::fabs(n[0]) < 0.6 ? 0.0 : 1.0, 0.0};
  u[0] = n[1] * a[2] - n[2] * a[1], u[1] = n[2] * a[0] - n[0] * a[2], u[2] = n[0] * a[1] - n[1] * a[0];
  const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int k = 0; k < 3; ++k) u[k] /= l;
  v[0] = n[1] * u[2] - n[2] * u[1], v[1] = n[2] * u[0] - n[0] * u[2], v[2] = n[0] * u[1] - n[1] * u[0];
}

}  // namespace

std::vector<double> adversarial_view_eyes(const SilhouetteMesh& mesh, const FlatForest& forest, std::size_t count,
                                          std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  auto unit = [&gen]() { return static_cast<double>(gen() >> 11) * (1.0 / 9007199254740992.0); };
  const double R = mesh.radius;
  const std::size_t nf = mesh.face_count();
  std::vector<double> eyes;
  auto add = [&](const double p[3]) {
    for (int k = 0; k < 3; ++k) eyes.push_back(p[k] + mesh.centre[k]);
  };
  const std::size_t per_kind = std::max<std::size_t>(1, count / 5);
  // On a face's plane, at several distances along it (the face test's value is ~0 there).
  for (std::size_t i = 0; i < per_kind; ++i) {
    const std::size_t f = gen() % nf;
    const float* pl = &mesh.planes[4 * f];
    const double n[3] = {pl[0], pl[1], pl[2]};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;
    double u[3], v[3];
    orthonormal(n, u, v);
    const double t = R * std::pow(10.0, -3.0 + 4.0 * unit()), phi = 2 * M_PI * unit();
    double p[3];
    for (int k = 0; k < 3; ++k)
      p[k] = mesh.centroids[3 * f + k] + t * (std::cos(phi) * u[k] + std::sin(phi) * v[k]);
    // Onto the float plane exactly (in double).
    const double g = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + pl[3];
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    for (int k = 0; k < 3; ++k) p[k] -= g / nn * n[k];
    add(p);
  }
  // A hair off the surface, outside and inside, at relative distances 1e-7 .. 1e-3 R.
  for (std::size_t i = 0; i < per_kind; ++i) {
    const std::size_t f = gen() % nf;
    const float* pl = &mesh.planes[4 * f];
    const double off = (i % 2 ? -1.0 : 1.0) * R * std::pow(10.0, -7.0 + 4.0 * unit());
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.centroids[3 * f + k] + off * pl[k];
    add(p);
  }
  // Very far: 1e2 .. 1e4 R.
  for (std::size_t i = 0; i < per_kind; ++i) {
    const double z = 1 - 2 * unit(), phi = 2 * M_PI * unit(), s = std::sqrt(std::fmax(0.0, 1 - z * z));
    const double d = R * std::pow(10.0, 2.0 + 2.0 * unit());
    const double p[3] = {d * s * std::cos(phi), d * s * std::sin(phi), d * z};
    add(p);
  }
  // On, just inside and just outside a cone's boundary, and at its apex.
  std::vector<std::size_t> with_cones;  // unit offsets of the nodes that have cones
  for (std::size_t u = 0; u < forest.stream.size(); u = forest.next_record(u)) {
    const float* a = forest.node_at(u).scaled_axis;
    if (a[0] != 0 || a[1] != 0 || a[2] != 0) with_cones.push_back(u);
  }
  for (std::size_t i = 0; i < 2 * per_kind && !with_cones.empty(); ++i) {
    const StreamNode& fn = forest.node_at(with_cones[gen() % with_cones.size()]);
    const bool front = gen() & 1;
    const float* apex = front ? fn.front_apex : fn.back_apex;
    double n[3] = {fn.scaled_axis[0], fn.scaled_axis[1], fn.scaled_axis[2]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double cos_t = 1.0 / len;  // |n / cos θ'| = 1 / cos θ'
    for (double& x : n) x = (front ? 1 : -1) * x / len;
    if (i % 8 == 0) {
      const double p[3] = {apex[0], apex[1], apex[2]};
      add(p);
      continue;
    }
    const double theta = std::acos(std::fmin(1.0, cos_t)) * (1.0 + (static_cast<double>(i % 3) - 1.0) * 1e-6);
    double u[3], v[3];
    orthonormal(n, u, v);
    const double phi = 2 * M_PI * unit(), d = R * std::pow(10.0, -3.0 + 4.0 * unit());
    double p[3];
    for (int k = 0; k < 3; ++k)
      p[k] = apex[k] + d * (std::cos(theta) * n[k] + std::sin(theta) * (std::cos(phi) * u[k] + std::sin(phi) * v[k]));
    add(p);
  }
  return eyes;
}

}  // namespace silclip
