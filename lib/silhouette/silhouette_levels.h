// silclip — the ladder of silhouette levels from one progressive hull (view-adaptive
// silhouette clipping, Sander et al. 2000, §8).
//
// Why: every outer level M^j of the progressive hull encloses the original and every coarser
// level M^i encloses M^j, so M^j can be drawn as the silhouette mesh (its silhouette extracted
// by its own forest) and M^i as its coarse hull. M^j's silhouette differs from the original's
// by at most its deviation, the one-sided distance from M^j to the original, bounded above by
// hull/deviation_bound.h; far away that is a fraction of a pixel (silhouette/level_choice.h
// picks the level per view), and extraction over M^j costs a fraction of the original's.
//
// What: levels[0] the original (deviation 0; its mesh, silhouette mesh and forest are the
// caller's and stay empty here), then the first outer level with at most face_ratio × the
// previous level's faces, and so on, while that level has at least coarsest_faces faces and the
// outer sequence has it. Each level ≥ 1 holds its compact mesh, its deviation bound against the
// original, its SilhouetteMesh (make_silhouette_mesh) and its FlatForest (build_silhouette_forest
// then flatten_forest, as the renderer's scene forest is built).
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/cancellation.h"
#include "hull/progressive_hull.h"
#include "mesh/raw_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// As kForestBuildVersion, for the ladder's own choices (its levels, their deviation bounds); the
// cache keys a ladder with this, kHullBuildVersion and kForestBuildVersion.
constexpr std::uint32_t kLadderBuildVersion = 1;

struct SilhouetteLevel {
  int hull_level = 0;            // ProgressiveHull level: 0 the original, +k outer after k collapses
  std::size_t faces = 0;
  double deviation = 0;          // DeviationBound::upper against the original; 0 for the original
  RawMesh mesh;                  // the level as a compact mesh (fans, lines, hull drawing use it);
                                 // EMPTY for level 0: the caller has the original
  SilhouetteMesh silhouette_mesh;  // EMPTY for level 0 (the caller's own forest is used)
  FlatForest forest;               // EMPTY for level 0
};

struct SilhouetteLadderOptions {
  double face_ratio = 0.5;         // each level has at most this fraction of the previous one's faces
  std::size_t coarsest_faces = 0;  // no level below this (0: as far as the outer sequence goes)
  ForestBuildOptions forest;       // every level's forest build (k_a/k_e; its cancel is overridden by `cancel`,
                                   // its progress by this build's `progress`)
  double deviation_tolerance = 0.05;
  unsigned threads = 0;            // 0: all cores
  const CancelFlag* cancel = nullptr;        // throws Cancelled
  std::function<void(double)> progress;      // [0, 1], never decreasing; may be empty
};

struct SilhouetteLadder {
  std::vector<SilhouetteLevel> levels;  // levels[0] the original (deviation 0); faces strictly decreasing
  std::string note;   // one line when the ladder is shorter than asked ("the outer sequence stops
                      // at 154 faces: 3 levels"), or when it has the original alone; "" otherwise
  double centre[3] = {0, 0, 0};  // the original's bounding sphere, as make_silhouette_mesh gives it
  double radius = 0;
  std::size_t forest_bytes() const;   // levels ≥ 1 (FlatForest::bytes())
  std::vector<double> deviations() const;  // per level, levels[0] first
};

// `hull`: a progressive hull of `original` with its outer sequence (its level is restored on
// return, also when the build throws). Levels: the original, then the first outer level with at
// most face_ratio × the previous level's faces, and so on down to coarsest_faces or the
// sequence's end. Shorter than asked (the note says so): when coarsest_faces > 0 and the outer
// sequence ends above the next level's faces while that is still ≥ coarsest_faces; the
// original alone always has a note. Throws InputError (core/input_error.h) with one line unless
// 0 < face_ratio < 1 and deviation_tolerance ≥ 0 (finite), and when `hull`'s original does not
// have `original`'s face count; Cancelled when `cancel` is set.
// progress: per level, the deviation bound then the forest, weighted by the level's faces.
SilhouetteLadder build_silhouette_ladder(const RawMesh& original, ProgressiveHull& hull,
                                         const SilhouetteLadderOptions& options);

}  // namespace silclip
