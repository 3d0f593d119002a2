// silclip — what the application's nesting inspector shows of one hull against the original,
// from the library's inspector (hull/nesting_inspection.h) in the form the panels draw: which
// vertices of the original are on the wrong side of it, the violation regions (largest first,
// with their boxes for the camera), the one-sided distances both ways with the hull's distance
// per vertex, and the volume ratio.
//
// The hull is "outer" (it must enclose the original) or "inner" (it must be enclosed). The
// hull's per-vertex gap is signed: its distance to the original, negative where the vertex is on
// the wrong side of the original (the inspector's exact verdict). The gap map's finer points are
// signed by the generalised winding number of the original (>= 1/2 inside).
//
// Runs on a BackgroundJob (app/workbench_session.h): `cancel` stops it between chunks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "background_job.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct InspectionRegion {
  std::size_t faces = 0, vertices = 0;
  double area = 0;       // of the original's surface
  double excursion = 0;  // largest distance of its vertices to the hull
  double point[3] = {0, 0, 0};  // the vertex where it is largest
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // its box
};

struct HullInspection {
  bool outer = true;
  std::vector<std::uint8_t> wrong_side;   // per original vertex
  std::vector<float> original_distance;   // per original vertex: to the hull
  std::vector<float> hull_gap;            // per hull vertex: signed distance to the original
  // The gap map's mesh: each hull face cut into n x n triangles (n up to 8, fewer for a large
  // hull: about 60,000 faces at most) with the signed distance at each of their corners, so a
  // coarse hull's gap varies across its faces as it does (tight in a face's middle, loose at
  // its corners) instead of being interpolated between its vertices.
  RawMesh display;
  std::vector<float> display_gap;
  double gap_min = 0, gap_max = 0;  // the range of display_gap on the right side (>= 0)
  double gap_p98 = 0;               // its 98th percentile: the top of the gap map's ramp
  std::vector<InspectionRegion> regions;  // the inspector's order: deepest first, then largest
  double hull_to_original_max = 0, hull_to_original_mean = 0;  // one-sided, over hull vertices
  double original_to_hull_max = 0, original_to_hull_mean = 0;  // over original vertices
  double wrong_side_max = 0;   // the largest distance of a wrong-side original vertex
  double volume_ratio = 0;     // hull's / original's
  bool nested = false;         // the independent check's verdict
  std::size_t self_intersections = 0;  // the hull's intersecting face pairs
  double diagonal = 0;         // of the original's bounding box
  std::size_t wrong_vertices = 0;
  std::string summary() const;
};

HullInspection inspect_hull(const RawMesh& original, const RawMesh& hull, bool outer, const CancelFlag* cancel,
                            JobProgress* progress);

}  // namespace silclip
