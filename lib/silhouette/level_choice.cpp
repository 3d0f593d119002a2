#include "silhouette/level_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/input_error.h"

namespace silclip {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double eye_distance(const ViewForLevels& view, const double centre[3]) {
  const double x = view.eye[0] - centre[0], y = view.eye[1] - centre[1], z = view.eye[2] - centre[2];
  return std::sqrt(x * x + y * y + z * z);
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The coarsest k in [lo, hi] with errors[k] within its threshold: τ, or (1 − h)·τ for a level
// coarser than the previous choice; lo when none is.
std::size_t coarsest_within(const std::vector<double>& errors, std::size_t lo, std::size_t hi, double tau,
                            double hysteresis, bool has_previous, std::size_t previous) {
  for (std::size_t k = hi + 1; k-- > lo;) {
    const double limit = has_previous && k > previous ? (1 - hysteresis) * tau : tau;
    if (errors[k] <= limit) return k;
  }
  return lo;
}

}  // namespace

double projected_length_px(const ViewForLevels& view, const double centre[3], double reach, double length) {
  if (!(view.fov_y_deg > 0 && view.fov_y_deg < 180) || !(view.width >= 1) || !(view.height >= 1)) return kInfinity;
  const double d = eye_distance(view, centre) - reach;
  if (!(d > 0)) return kInfinity;
  const double t = std::tan(0.5 * view.fov_y_deg * M_PI / 180.0);
  const double focal = 0.5 * view.height / t;
  const double aspect = static_cast<double>(view.width) / view.height;
  const double tan2_phi = t * t * (1 + aspect * aspect);
  const double cos2_phi = 1 / (1 + tan2_phi);
  return focal * length / (d * cos2_phi);
}

LevelChooser::LevelChooser(double tau_px, double tau_interior_px, double hysteresis)
    : tau_(tau_px), tau_interior_(tau_interior_px), hysteresis_(hysteresis) {
  if (!(std::isfinite(tau_px) && tau_px > 0 && tau_px <= 100))
    throw InputError("the silhouette tolerance tau must be a number of pixels in (0, 100], not " + number(tau_px));
  if (!(std::isfinite(tau_interior_px) && tau_interior_px >= tau_px && tau_interior_px <= 1000))
    throw InputError("the interior tolerance must be a number of pixels from tau (" + number(tau_px) +
                     ") to 1000, not " + number(tau_interior_px));
  if (!(std::isfinite(hysteresis) && hysteresis >= 0 && hysteresis < 1))
    throw InputError("the level hysteresis must be a fraction in [0, 1), not " + number(hysteresis));
}

void LevelChooser::reset() {
  has_previous_ = false;
  previous_silhouette_ = previous_hull_ = 0;
}

LevelChoice LevelChooser::choose(const ViewForLevels& view, const double centre[3], double radius,
                                 const std::vector<double>& deviations, std::size_t max_hull) {
  LevelChoice c;
  const double distance = eye_distance(view, centre);
  c.near = !(distance > radius);
  if (deviations.empty() || c.near) {
    has_previous_ = true;
    previous_silhouette_ = previous_hull_ = 0;
    return c;
  }
  const std::size_t n = deviations.size();
  std::vector<double> errors(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double dev = deviations[k];
    errors[k] = std::isfinite(dev) && dev >= 0 ? projected_length_px(view, centre, radius + dev, dev) : kInfinity;
  }
  const std::size_t cap = std::min(max_hull, n - 1);
  c.silhouette =
      coarsest_within(errors, 0, cap, tau_, hysteresis_, has_previous_, previous_silhouette_);
  c.hull = coarsest_within(errors, c.silhouette, cap, tau_interior_, hysteresis_, has_previous_, previous_hull_);
  c.silhouette_error_px = errors[c.silhouette];
  c.hull_error_px = errors[c.hull];
  has_previous_ = true;
  previous_silhouette_ = c.silhouette;
  previous_hull_ = c.hull;
  return c;
}

}  // namespace silclip
