// silclip — each preprocessing stage through the cache (io/preprocess_cache.h): the result read
// back when an entry for the same input and options is there and passes its checks, else built
// as without the cache and stored. A hit gives exactly what the build gives (bit for bit: the
// tests compare both); the caller cannot tell them apart but by `hit`.
//
// Keys: the content of the original as loaded (content_key: positions, triangles, colours,
// texture coordinates, the texture's pixels) and every option that changes the result, plus
// kCacheFormatVersion. A "mesh" entry (load_mesh_cached) is keyed by the model's name as given
// (with the current folder when it is relative: the paths the mesh records depend on it), the
// file's bytes (a built-in: its name alone) and the load options, and records the other files
// the model named (glTF buffers and images, OBJ material libraries, the texture) with their own
// hashes: a hit needs each of them unchanged, else it is a miss and the entry is replaced.
//
// Every function builds on a miss, on a disabled cache, and when an entry fails its checks
// (then with the cache's notice); what cannot be stored (a read-only folder) is only a notice.
// Build errors and Cancelled pass through unchanged; nothing is stored for them.
#pragma once
#include <string>

#include "bake/bake_maps.h"
#include "hull/progressive_hull.h"
#include "io/preprocess_cache.h"
#include "mesh/load_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/frustum_culling.h"
#include "silhouette/silhouette_levels.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// XXH3-128 of the mesh's arrays (positions, triangles, colours, corner texture coordinates,
// corner normals, the decoded texture's size and pixels), 32 hex digits.
std::string content_key(const RawMesh& mesh);

// load_mesh(model, options) through the cache (key: the model file's bytes or built-in name,
// every LoadOptions field, the files it named).
LoadedMesh load_mesh_cached(PreprocessCache& cache, const std::string& model, const LoadOptions& options,
                            bool* hit = nullptr);

// ProgressiveHull::build(original, options) (key: content_key, target_faces, outer, inner,
// check_intersections, max_valence, max_normal_change_deg, box_edge_lengths; not cancel nor
// progress). On a hit, progress is called once with 1.
ProgressiveHull build_hull_cached(PreprocessCache& cache, const RawMesh& original, const HullOptions& options,
                                  bool* hit = nullptr);

// The original's forest as the renderer needs it: make_silhouette_mesh, build_silhouette_forest +
// flatten_forest, build_frustum_bounds (key: content_key, k_a, k_e, estimate, probability,
// sample_views, spatial_chunks; not threads, cancel nor progress). SilhouetteMesh::centroids
// (build time only: flatten_forest reads them) is empty, on a hit and after a build alike.
// stats and chunk_roots are the build's (SilhouetteForest::chunk_roots), kept with the entry.
struct ForestParts {
  SilhouetteMesh mesh;
  FlatForest forest;
  FrustumBounds bounds;
  ForestBuildStats stats;
  std::vector<std::uint32_t> chunk_roots;
};
ForestParts build_forest_cached(PreprocessCache& cache, const RawMesh& original, const ForestBuildOptions& options,
                                bool* hit = nullptr, unsigned threads = 0);

// build_silhouette_ladder(original, hull, options) (key: content_key, the hull sequence's own
// content — its records —, face_ratio, coarsest_faces, deviation_tolerance, the forest options).
// Each level's SilhouetteMesh::centroids is empty, on a hit and after a build alike.
SilhouetteLadder build_ladder_cached(PreprocessCache& cache, const RawMesh& original, ProgressiveHull& hull,
                                     const SilhouetteLadderOptions& options, bool* hit = nullptr);

// bake_maps(original, coarse, options) (key: content_key of both meshes, texels_per_face, gutter,
// sampler, max_distance, the texture's size and pixels).
BakeResult bake_maps_cached(PreprocessCache& cache, const RawMesh& original, const RawMesh& coarse,
                            const BakeOptions& options, bool* hit = nullptr);

}  // namespace silclip
