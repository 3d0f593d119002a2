// silclip — seeded random eye points (see random_views.h).
#include "silhouette/random_views.h"

#include <cmath>
#include <random>

namespace silclip {

std::vector<double> random_view_eyes(const double centre[3], double radius, std::size_t count, std::uint64_t seed,
                                     double distance_in_radii) {
  std::mt19937_64 gen(seed);
  auto unit = [&gen]() { return static_cast<double>(gen() >> 11) * (1.0 / 9007199254740992.0); };
  std::vector<double> eyes(3 * count);
  const double d = distance_in_radii * radius;
  for (std::size_t i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * unit(), phi = 2.0 * M_PI * unit();
    const double s = std::sqrt(std::fmax(0.0, 1.0 - z * z));
    eyes[3 * i] = centre[0] + d * s * std::cos(phi);
    eyes[3 * i + 1] = centre[1] + d * s * std::sin(phi);
    eyes[3 * i + 2] = centre[2] + d * z;
  }
  return eyes;
}

std::vector<double> orbit_view_eyes(const double centre[3], double radius, std::size_t count, std::uint64_t seed,
                                    double distance_in_radii) {
  const double origin[3] = {0, 0, 0};
  const std::vector<double> a = random_view_eyes(origin, 1.0, 1, seed, 1.0);  // the axis, unit
  // Two unit vectors spanning the plane orthogonal to the axis.
  const double pick[3] = {std::fabs(a[0]) < 0.9 ? 1.0 : 0.0, std::fabs(a[0]) < 0.9 ? 0.0 : 1.0, 0.0};
  double u[3] = {a[1] * pick[2] - a[2] * pick[1], a[2] * pick[0] - a[0] * pick[2], a[0] * pick[1] - a[1] * pick[0]};
  const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u) x /= lu;
  const double v[3] = {a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2], a[0] * u[1] - a[1] * u[0]};
  std::vector<double> eyes(3 * count);
  const double d = distance_in_radii * radius;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(count);
    for (int k = 0; k < 3; ++k) eyes[3 * i + k] = centre[k] + d * (std::cos(t) * u[k] + std::sin(t) * v[k]);
  }
  return eyes;
}

}  // namespace silclip
