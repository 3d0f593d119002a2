#include "silhouette/silhouette_levels.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/input_error.h"
#include "hull/deviation_bound.h"
#include "hull/one_sided_distance.h"

namespace silclip {

std::size_t SilhouetteLadder::forest_bytes() const {
  std::size_t b = 0;
  for (std::size_t k = 1; k < levels.size(); ++k) b += levels[k].forest.bytes();
  return b;
}

std::vector<double> SilhouetteLadder::deviations() const {
  std::vector<double> d;
  d.reserve(levels.size());
  for (const SilhouetteLevel& l : levels) d.push_back(l.deviation);
  return d;
}

namespace {

// Puts the hull back at its level whatever happens.
struct LevelGuard {
  ProgressiveHull& hull;
  int level;
  ~LevelGuard() { hull.set_level(level); }
};

// The bounding sphere exactly as make_silhouette_mesh computes it (box centre, largest
// distance to a vertex), without building the original's planes and edges.
void bounding_sphere(const RawMesh& mesh, double centre[3], double& radius) {
  const std::size_t nv = mesh.vertex_count();
  if (nv == 0) return;
  const double* P = mesh.positions.data();
  double lo[3] = {P[0], P[1], P[2]}, hi[3] = {P[0], P[1], P[2]};
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], P[3 * v + k]), hi[k] = std::max(hi[k], P[3 * v + k]);
  for (int k = 0; k < 3; ++k) centre[k] = 0.5 * (lo[k] + hi[k]);
  double r2 = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (P[3 * v + k] - centre[k]) * (P[3 * v + k] - centre[k]);
    r2 = std::max(r2, s);
  }
  radius = std::sqrt(r2);
}

// Reports progress never decreasing, clamped to [0, 1].
class Progress {
 public:
  explicit Progress(const std::function<void(double)>& f) : f_(f) {}
  void operator()(double x) {
    if (!f_) return;
    x = std::min(1.0, std::max(x, last_));
    if (x > last_ || !started_) {
      started_ = true;
      last_ = x;
      f_(x);
    }
  }

 private:
  const std::function<void(double)>& f_;
  double last_ = 0;
  bool started_ = false;
};

}  // namespace

SilhouetteLadder build_silhouette_ladder(const RawMesh& original, ProgressiveHull& hull,
                                         const SilhouetteLadderOptions& options) {
  if (!(options.face_ratio > 0 && options.face_ratio < 1))
    throw InputError("the ladder's face ratio must be between 0 and 1 (exclusive), not " +
                     std::to_string(options.face_ratio));
  if (!(options.deviation_tolerance >= 0 && std::isfinite(options.deviation_tolerance)))
    throw InputError("the ladder's deviation tolerance must be a finite number >= 0, not " +
                     std::to_string(options.deviation_tolerance));
  if (hull.original().face_count() != original.face_count())
    throw InputError("the progressive hull was built from another mesh (" +
                     std::to_string(hull.original().face_count()) + " faces, not " +
                     std::to_string(original.face_count()) + ")");
  throw_if_cancelled(options.cancel);

  SilhouetteLadder ladder;
  bounding_sphere(original, ladder.centre, ladder.radius);
  SilhouetteLevel base;
  base.hull_level = 0;
  base.faces = original.face_count();
  ladder.levels.push_back(std::move(base));

  // The levels first (face counts only), so progress can weigh them.
  std::vector<std::pair<int, std::size_t>> plan;
  std::size_t previous = original.face_count();
  int previous_level = 0;
  bool sequence_ended = false;
  std::size_t next_target = 0;
  for (;;) {
    next_target = static_cast<std::size_t>(std::floor(options.face_ratio * static_cast<double>(previous)));
    if (next_target < std::max<std::size_t>(options.coarsest_faces, 4)) break;  // asked for no coarser
    const int level = hull.level_for_faces(next_target, false);
    const std::size_t faces = hull.faces_at_level(level);
    if (level <= previous_level || faces > next_target) {
      sequence_ended = true;
      break;
    }
    plan.emplace_back(level, faces);
    previous = faces;
    previous_level = level;
  }
  const std::size_t sequence_end = hull.faces_at_level(hull.max_level());
  if (plan.empty()) {
    std::ostringstream s;
    if (sequence_ended)
      s << "the outer sequence stops at " << sequence_end << " faces, above " << next_target
        << " (face ratio " << options.face_ratio << "): the original alone";
    else
      s << "no outer level between " << options.coarsest_faces << " and " << next_target
        << " faces (face ratio " << options.face_ratio << "): the original alone";
    ladder.note = s.str();
  } else if (sequence_ended && options.coarsest_faces > 0) {
    std::ostringstream s;
    s << "the outer sequence stops at " << sequence_end << " faces: " << plan.size() + 1 << " levels";
    ladder.note = s.str();
  }

  double total = 0;
  for (const auto& p : plan) total += 2.0 * static_cast<double>(p.second);
  Progress progress(options.progress);
  progress(0);
  if (plan.empty()) {
    progress(1);
    return ladder;
  }

  const LevelGuard guard{hull, hull.level()};
  const SurfaceDistance to_original(original, options.threads, options.cancel);
  double done = 0;
  for (const auto& p : plan) {
    throw_if_cancelled(options.cancel);
    SilhouetteLevel level;
    level.hull_level = p.first;
    hull.set_level(p.first);
    level.mesh = hull.mesh();
    level.faces = level.mesh.face_count();
    const double w = static_cast<double>(p.second);
    const double bound_start = done;
    level.deviation = deviation_bound(level.mesh, to_original, options.deviation_tolerance, options.threads,
                                      options.cancel, [&](double x) { progress((bound_start + w * x) / total); })
                          .upper;
    done += w;
    progress(done / total);
    level.silhouette_mesh = make_silhouette_mesh(level.mesh);
    ForestBuildOptions fo = options.forest;
    fo.cancel = options.cancel;
    const double start = done;
    fo.progress = [&](double x) { progress((start + 0.9 * w * std::min(1.0, std::max(0.0, x))) / total); };
    const SilhouetteForest tree = build_silhouette_forest(level.silhouette_mesh, fo);
    level.forest = flatten_forest(level.silhouette_mesh, tree, options.threads, options.cancel);
    done += w;
    progress(done / total);
    ladder.levels.push_back(std::move(level));
  }
  return ladder;
}

}  // namespace silclip
