// silclip — the nesting check's one-line report (see NestingReport::message, nesting_check.h).
#include <cstdio>
#include <string>

#include "hull/nesting_check.h"

namespace silclip {

std::string NestingReport::message() const {
  char buf[512];
  if (nested()) {
    std::snprintf(buf, sizeof buf,
                  "nested: %zu points (%zu on the surface, %zu decided exactly), min winding "
                  "%.6g; %zu inner edges and %zu outer edges, none crossing%s",
                  points_tested, points_on_surface, points_exact, min_winding, edges_tested,
                  outer_edges_tested, unresolved ? " (some decisions conservative)" : "");
    return buf;
  }
  std::string what;
  if (points_outside) {
    const Point& p = first_outside;
    if (p.vertex >= 0)
      std::snprintf(buf, sizeof buf, "inner vertex %lld", static_cast<long long>(p.vertex));
    else if (p.sample == 0)
      std::snprintf(buf, sizeof buf, "the centroid of inner face %lld", static_cast<long long>(p.face));
    else
      std::snprintf(buf, sizeof buf, "sample %d of inner face %lld", p.sample,
                    static_cast<long long>(p.face));
    what = buf;
    std::snprintf(buf, sizeof buf, " at (%.17g, %.17g, %.17g) is outside (winding %.6g)",
                  p.position[0], p.position[1], p.position[2], p.winding);
    what += buf;
  } else if (edges_crossing) {
    std::snprintf(buf, sizeof buf, "inner edge %lld-%lld leaves the outer mesh (through face %lld)",
                  static_cast<long long>(first_crossing.a), static_cast<long long>(first_crossing.b),
                  static_cast<long long>(first_crossing.face));
    what = buf;
  } else {
    std::snprintf(buf, sizeof buf,
                  "outer edge %lld-%lld enters the inner mesh (through face %lld)",
                  static_cast<long long>(first_outer_crossing.a),
                  static_cast<long long>(first_outer_crossing.b),
                  static_cast<long long>(first_outer_crossing.face));
    what = buf;
  }
  std::snprintf(buf, sizeof buf,
                "not nested: %s; %zu of %zu points outside, %zu of %zu inner edges and %zu of "
                "%zu outer edges crossing",
                what.c_str(), points_outside, points_tested, edges_crossing, edges_tested,
                outer_edges_crossing, outer_edges_tested);
  return buf;
}

}  // namespace silclip

