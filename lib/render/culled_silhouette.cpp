#include "render/culled_silhouette.h"

#include <chrono>
#include <cmath>

#include "geom/ray_crossings.h"

namespace silclip {

CullingData build_culling_data(const FlatForest& forest, const RawMesh& original, const SilhouetteMesh& mesh,
                               unsigned threads) {
  CullingData d;
  d.bounds = build_frustum_bounds(forest, original, mesh.centre, threads);
  FaceBvhOptions o;
  o.threads = threads;
  d.faces.build(original.positions.data(), original.triangles.data(), original.face_count(), o);
  return d;
}

CulledView extract_culled_view(const CullingData& data, const FlatForest& forest, const SilhouetteMesh& mesh,
                               const RawMesh& original, const CullingCamera& c, std::uint64_t* out) {
  CulledView v;
  const ScreenView& screen = v.screen = make_screen_view(c.eye, c.target, c.up, c.fov_y_deg, c.aspect, c.near_distance,
                                             kCullMarginPx, c.height_px);
  // The culling frustum is the screen with its guard band: the same half-angles.
  const double fov_culled = 2.0 * std::atan(screen.tan_half_y) * 180.0 / 3.14159265358979323846;
  const double aspect_culled = screen.tan_half_x / screen.tan_half_y;
  const ViewFrustum frustum = make_view_frustum(mesh.centre, c.eye, c.target, c.up, fov_culled, aspect_culled);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  float eye[3];
  eye_to_local(mesh, c.eye, eye);
  v.edges = extract_silhouette_in_frustum(forest, data.bounds, frustum, original, mesh.centre, eye, out, &v.stats,
                                          &v.cull);
  const auto t1 = Clock::now();
  const double reach = 2.0 * mesh.radius;
  const ReferenceWinding crossings = [&](const double e[3], const double dir[3], int* w) {
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    double to_centre = 0;
    for (int k = 0; k < 3; ++k) to_centre += (mesh.centre[k] - e[k]) * (mesh.centre[k] - e[k]);
    const double t = std::sqrt(to_centre) + reach;
    const double f[3] = {e[0] + dir[0] / n * t, e[1] + dir[1] / n * t, e[2] + dir[2] / n * t};
    const RayCrossings r = ray_crossings(data.faces, original, e, f);
    if (r.degenerate) return false;
    // The extracted silhouette bounds the faces its float predicate calls front-facing, each
    // projected with its true orientation: +1 where the eye sees it from in front, −1 for a
    // face nearly edge-on that the float planes call front-facing but is not.
    int sum = 0;
    for (std::size_t i = 0; i < r.faces.size(); ++i)
      if (face_front(&mesh.planes[4 * std::size_t{r.faces[i]}], eye)) sum += r.sides[i];
    *w = sum;
    return true;
  };
  v.contours = close_culled_contours(out, v.edges, original.positions.data(), screen, crossings);
  v.extract_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  v.close_ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  return v;
}

}  // namespace silclip
