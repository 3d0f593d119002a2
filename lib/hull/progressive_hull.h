// silclip — ProgressiveHull: the nested sequence inner-coarsest … original … outer-coarsest
// (Sander et al. 2000, §3).
//
// Built by edge collapses ordered by the increase in enclosed volume. For the collapse of edge
// (a, b) into v, each face of the neighbourhood before the collapse (F^{i+1}) constrains v to lie
// on or outside its plane; among those positions v minimises the volume (a 3-variable LP,
// hull_placement.h). Every level then encloses the next finer one: M^0 ⊇ M^1 ⊇ … ⊇ M^n. Inner
// hulls are the same construction on the reversed mesh. A collapse is refused when the program
// is infeasible or only bounded by its box, when the link condition fails, when the new faces
// would intersect each other or the faces around them, or when an optional quality guard says
// no; every refusal is counted by reason.
//
// The sequence is the original mesh plus collapse records; level 0 is the original, level +k
// the outer hull after k collapses, level −k the inner hull after k collapses. set_level()
// walks there record by record.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hull/collapse_record.h"
#include "core/cancellation.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct HullOptions {
  std::size_t target_faces = 0;     // stop when a direction reaches this many faces (0: as far as it goes)
  bool outer = true, inner = false; // which directions to build
  bool check_intersections = true;  // refuse collapses whose new faces intersect the faces around them
  // Quality guards, lenient by default (0 = off); each refusal is counted.
  std::size_t max_valence = 0;      // of the merged vertex
  double max_normal_change_deg = 0; // between a face before and after the collapse
  double box_edge_lengths = 4.0;    // LP box half-width, in multiples of the longest local edge
  const CancelFlag* cancel = nullptr; // set from another thread: build() throws Cancelled
  // Called on the build's thread every 256 steps with the fraction done, in [0, 1] and never
  // decreasing: collapses done over collapses expected ((faces - target_faces) / 2 per
  // direction), the directions one after the other. Null: not called.
  std::function<void(double)> progress;
};

// Why collapses were refused (candidate evaluations, not distinct edges).
struct HullRefusals {
  std::size_t link_condition = 0, infeasible = 0, box_limited = 0, rounding = 0, degenerate = 0,
              intersection = 0, valence = 0, normal_change = 0;
  std::size_t total() const {
    return link_condition + infeasible + box_limited + rounding + degenerate + intersection + valence +
           normal_change;
  }
};

struct HullBuildStats {
  std::size_t collapses = 0;
  std::size_t evaluations = 0;      // LP placements computed
  HullRefusals refused;
  double time_s = 0;
};

// What a build of this code gives, as far as the preprocessing cache knows it (io/cached_preprocessing.h
// keys every entry with it): raise it with any change to the sequence a build gives (the queue's
// order, the placement, a check), so no entry an older build stored is read back.
constexpr std::uint32_t kHullBuildVersion = 1;

class ProgressiveHull {
 public:
  // The original must be closed, oriented and manifold (load_mesh with require_closed).
  static ProgressiveHull build(const RawMesh& original, const HullOptions& options);

  int min_level() const { return -static_cast<int>(inner_.size()); }
  int max_level() const { return static_cast<int>(outer_.size()); }
  int level() const { return level_; }
  std::size_t faces_at_level(int level) const;
  // The first level, counting from the original, with at most `faces` faces; the coarsest level
  // when the sequence ends above `faces`.
  int level_for_faces(std::size_t faces, bool inner) const;

  // Steps record by record; O(valence) per level crossed.
  void set_level(int level);
  std::size_t face_count() const { return live_faces_; }
  // The current level as a compact mesh (unreferenced vertices dropped).
  RawMesh mesh() const;

  const HullBuildStats& outer_stats() const { return outer_stats_; }
  const HullBuildStats& inner_stats() const { return inner_stats_; }
  // Why the inner or outer sequence stopped above the `asked` faces it was built towards: its
  // coarsest face count and the refusals by reason (every edge left could not collapse); ""
  // when it got there.
  std::string why_stopped(bool inner, std::size_t asked) const;
  const RawMesh& original() const { return original_; }

  // One sequence from two builds of the same original: the outer sequence of `outer` (built
  // with outer only, say) and the inner sequence of `inner` (inner only), with their stats, at
  // level 0 — the same levels as one build of both directions (the directions are built
  // independently). The two builds can then run at once. InputError when the originals'
  // positions or triangles differ.
  static ProgressiveHull join(ProgressiveHull outer, ProgressiveHull inner);

  // Binary file: the original mesh and both record lists. Written atomically.
  void save(const std::string& path) const;
  static ProgressiveHull load(const std::string& path);
  // The same format in memory (save/load go through these). from_bytes checks every size and
  // index before anything is applied (InputError "<what>: …"). The build statistics are not part
  // of the format; set_stats() gives a hull read back the statistics of its build (the cache
  // keeps them beside the bytes).
  std::string to_bytes() const;
  static ProgressiveHull from_bytes(std::string_view bytes, const std::string& what);
  void set_stats(const HullBuildStats& outer, const HullBuildStats& inner);

 private:
  void apply(const CollapseRecord& r, const std::vector<std::uint32_t>& changed, bool forward);

  RawMesh original_;
  std::vector<CollapseRecord> outer_, inner_;
  std::vector<std::uint32_t> outer_changed_, inner_changed_;  // face ids, indexed by records
  HullBuildStats outer_stats_, inner_stats_;
  // Current state: positions and faces of the original, updated by records.
  std::vector<double> positions_;
  std::vector<std::uint32_t> triangles_;
  std::vector<std::uint8_t> alive_;
  std::size_t live_faces_ = 0;
  int level_ = 0;

  friend struct HullBuilder;
};

// The outer hull of `original` with `faces` faces (or the fewest it reaches, when no collapse
// is left): the one call the commands and tests make when they only need that one level.
// `original` itself when faces >= its face count.
RawMesh outer_hull_mesh(const RawMesh& original, std::size_t faces);

}  // namespace silclip
