// silclip — the flat alternative to the forest: meshlet-style clusters, no hierarchy.
//
// What users reach for today (cluster culling as in meshoptimizer's meshlets): faces grouped
// into connected clusters of about `cluster_faces` faces by breadth-first region growing over
// face adjacency (seeds in face order), each cluster one root with no children that holds the
// edges whose left face it contains. The same anchored cones and the same run time as the
// forest (flat_forest.h), so the comparison isolates the hierarchy.
#pragma once
#include <cstddef>

#include "silhouette/forest_builder.h"

namespace silclip {

SilhouetteForest build_flat_clusters(const SilhouetteMesh& mesh, std::size_t cluster_faces = 128);

}  // namespace silclip
