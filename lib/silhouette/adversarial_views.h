// silclip — eye points chosen to break a silhouette extractor, which must still return brute
// force's set on each: on a face's plane, a hair off the surface on either side, very far away,
// on and beside the boundaries of the forest's cones, and at the cones' apexes. Local
// float-frame positions are returned as absolute eyes (add nothing: eye_to_local rounds them the
// same way every path does).
#pragma once
#include <cstdint>
#include <vector>

#include "silhouette/flat_forest.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// 3 doubles per view, about `count` views in all, seeded.
std::vector<double> adversarial_view_eyes(const SilhouetteMesh& mesh, const FlatForest& forest, std::size_t count,
                                          std::uint64_t seed);

}  // namespace silclip
