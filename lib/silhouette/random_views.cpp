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

}  // namespace silclip
