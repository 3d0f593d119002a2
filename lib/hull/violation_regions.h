// silclip — the violation regions of the nesting inspector (hull/nesting_inspection.h): the
// original's faces on the wrong side of a hull, in connected clusters.
//
// What: the flagged faces are joined through the edges they share (an edge is the unordered
// pair of its vertex indices; union–find over the flagged faces' edges, sorted), so two
// clusters touching only at a vertex stay two. Each cluster's area is the sum of its faces'
// areas; its excursion the largest of the candidates (a distance from the hull's surface and a
// point) attached to its faces. Sorted largest first: by excursion, then area, then lowest face.
#pragma once
#include <cstdint>
#include <vector>

#include "hull/nesting_inspection.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct ExcursionCandidate {
  std::uint32_t face = 0;  // a flagged face of the original it belongs to
  double distance = 0;     // from the hull's surface
  double point[3] = {0, 0, 0};
};

// The clusters alone: per face of `mesh`, its cluster (numbered in the order of their lowest
// face) or -1 where not flagged; *count (when not null) receives the number of clusters.
std::vector<std::int32_t> face_clusters(const RawMesh& mesh, const std::vector<std::uint8_t>& flagged,
                                        std::size_t* count = nullptr);

// flagged: per face of `mesh`, nonzero when on the wrong side. face_region (when not null)
// receives, per face, the index of its region in the returned order, or -1.
std::vector<ViolationRegion> violation_regions(const RawMesh& mesh, const std::vector<std::uint8_t>& flagged,
                                               const std::vector<ExcursionCandidate>& candidates,
                                               double diagonal, std::vector<std::int32_t>* face_region);

}  // namespace silclip
