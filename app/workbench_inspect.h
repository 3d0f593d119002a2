// silclip — what the application's nesting inspector shows of one hull against the original:
// which vertices of the original are on the wrong side of it, the regions they form, the
// one-sided distances both ways with the hull's distance per vertex, and the volume ratio.
//
// The hull is "outer" (it must enclose the original: an original vertex outside it is on the
// wrong side) or "inner" (it must be enclosed: an original vertex inside it is). Sides are read
// from the generalised winding number of the hull at the original's vertices (>= 1/2 inside,
// geom/winding_number.h); distances are to the nearest point of the other surface
// (geom/face_bvh.h closest). The hull's per-vertex gap is signed: positive on the right side of
// the original (outside it for an outer hull, inside for an inner one), negative on the wrong
// side. A region is a connected set of wrong-side original vertices (through the original's
// edges): its area (a third of each face's area per wrong-side corner), its excursion (the
// largest distance of its vertices to the hull) and the point where it is largest.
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
  std::size_t vertices = 0;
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
  std::vector<InspectionRegion> regions;  // largest area first
  double hull_to_original_max = 0, hull_to_original_mean = 0;  // one-sided, over hull vertices
  double original_to_hull_max = 0, original_to_hull_mean = 0;  // over original vertices
  double wrong_side_max = 0;   // the largest distance of a wrong-side original vertex
  double volume_ratio = 0;     // hull's / original's
  double diagonal = 0;         // of the original's bounding box
  std::size_t wrong_vertices = 0;
  std::string summary() const;
};

HullInspection inspect_hull(const RawMesh& original, const RawMesh& hull, bool outer, const CancelFlag* cancel,
                            JobProgress* progress);

}  // namespace silclip
