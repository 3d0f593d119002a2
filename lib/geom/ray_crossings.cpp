#include "geom/ray_crossings.h"

#include <algorithm>
#include <cmath>

#include "geom/robust_predicates.h"

namespace silclip {

RayCrossings ray_crossings(const FaceBvh& bvh, const RawMesh& mesh, const double e[3], const double f[3]) {
  RayCrossings out;
  const double* P = mesh.positions.data();
  const std::uint32_t* T = mesh.triangles.data();
  // The pad only widens the candidate set (the slab test's rounding); the predicates decide.
  double scale = 0;
  for (int k = 0; k < 3; ++k) scale = std::max({scale, std::fabs(e[k]), std::fabs(f[k])});
  bvh.query_segment(e, f, 1e-12 * (scale + 1.0), [&](std::uint32_t face) {
    const double* a = P + 3 * std::size_t{T[3 * std::size_t{face}]};
    const double* b = P + 3 * std::size_t{T[3 * std::size_t{face} + 1]};
    const double* c = P + 3 * std::size_t{T[3 * std::size_t{face} + 2]};
    const int se = orient3d(a, b, c, e), sf = orient3d(a, b, c, f);
    if (se == 0 || sf == 0) {
      // An endpoint on the face's plane: degenerate only when it may lie on the face itself.
      out.degenerate = true;
      return false;
    }
    if (se == sf) return true;
    const int s0 = orient3d(e, f, a, b), s1 = orient3d(e, f, b, c), s2 = orient3d(e, f, c, a);
    if ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0)) {
      (se > 0 ? out.front : out.back) += 1;
      out.faces.push_back(face);
      out.sides.push_back(se > 0 ? 1 : -1);
    } else if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) {
      out.degenerate = true;  // through an edge or a vertex of the face
      return false;
    }
    return true;
  });
  return out;
}

}  // namespace silclip
