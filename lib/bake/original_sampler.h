// silclip — OriginalSampler: where a point of the coarse hull lands on the dense original.
//
// The texture and normal maps of the coarse hull (Sander et al., "Silhouette Clipping",
// SIGGRAPH 2000, §4) are filled texel by texel: the texel's position p on its coarse face and the
// interpolated normal n there give a line p + t·n, and the texel takes the original's attributes
// at the intersection of that line with the original nearest to p ("normal shooting"). Where the
// line meets nothing within a distance limit, the closest point of the original is used instead.
// The closest point everywhere is the parametrisation of Cignoni et al., "A general method for
// preserving attribute values on simplified meshes" (IEEE Visualization 1998), kept here for the
// paper's comparison (its Figures 4 and 5: closest point is discontinuous in concave regions).
//
// One Embree 3 scene of the original, built once (RTC_BUILD_QUALITY_HIGH, robust intersection),
// in coordinates relative to the centre of the original's bounding box, so that a model far from
// the origin keeps its float precision. Query points and returned positions are absolute; the
// centre is subtracted in double before anything is rounded to float. Rays go to Embree in
// packets of 16, queries are split into chunks shared by one thread per core (geom/parallel_for;
// a set CancelFlag stops them between chunks and the call throws Cancelled). Positions and
// distances are finished in double on the original's double coordinates (the hit is moved onto
// its face's plane along the line), so a query point on the surface gets distance 0 up to the
// rounding of the query point itself.
//
// Nothing here touches GL; the sampler is safe to use from several threads at once.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/cancellation.h"
#include "mesh/raw_mesh.h"

namespace silclip {

// Where one query landed on the original.
struct SampleHit {
  std::uint32_t face = 0xffffffff;  // face of the original hit (0xffffffff: none — the mesh has no
                                    // face with finite corners, or the query point is not finite)
  float u = 0, v = 0;               // Embree barycentrics: point = (1-u-v)·p0 + u·p1 + v·p2
  float position[3] = {0, 0, 0};    // the point on the original, absolute (the query point when none)
  float distance = 0;               // from the query point (+inf when none)
  std::uint8_t fallback = 0;        // 1: normal shooting found nothing within the limit, closest
                                    // point used (shoot() only; also for a zero or non-finite direction)
};

class OriginalSampler {
 public:
  // Builds the Embree scene of `original` (positions, triangles; nothing else is read). Faces with
  // an index out of range are kept as empty faces that are never hit; degenerate faces are fine.
  // Throws std::runtime_error when Embree cannot make a device or build the scene.
  explicit OriginalSampler(const RawMesh& original);
  ~OriginalSampler();
  OriginalSampler(const OriginalSampler&) = delete;
  OriginalSampler& operator=(const OriginalSampler&) = delete;

  // Normal shooting (paper §4). For each query point p (points: 3·count floats, absolute) with
  // direction n (directions: 3·count floats, any non-zero length), the intersection of the line
  // p + t·n̂ with the original that has the smallest |t|, t in [-max_distance, +max_distance]
  // (two rays, along +n̂ and −n̂; a tie goes to +n̂). No intersection, a zero or non-finite n, or
  // max_distance not > 0: the closest point on the original, with fallback = 1. out: count hits.
  void shoot(const float* points, const float* directions, std::size_t count, float max_distance,
             SampleHit* out, const CancelFlag* cancel = nullptr) const;

  // Closest-point parametrisation (Cignoni et al. 1998): the exact closest point on the original
  // for each query point (points: 3·count floats, absolute). fallback is always 0. out: count hits.
  void closest(const float* points, std::size_t count, SampleHit* out,
               const CancelFlag* cancel = nullptr) const;

  // Length of the diagonal of the original's bounding box (0 for an empty mesh); distance limits
  // are given relative to it.
  double bounding_diagonal() const;

 private:
  struct Scene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace silclip
