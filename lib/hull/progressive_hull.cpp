#include "hull/progressive_hull.h"

#include <cstring>
#include <fstream>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "mesh/mesh_measures.h"

namespace silclip {

void build_hull_direction(const RawMesh& raw, const HullOptions& opt, HullBuildStats& stats,
                          std::vector<CollapseRecord>& records, std::vector<std::uint32_t>& changed);

ProgressiveHull ProgressiveHull::build(const RawMesh& original, const HullOptions& options) {
  ProgressiveHull h;
  h.original_.positions = original.positions;
  h.original_.triangles = original.triangles;
  // Each direction's progress as its share of the whole: the outer first, then the inner.
  const int directions = (options.outer ? 1 : 0) + (options.inner ? 1 : 0);
  auto direction_options = [&](int done_before) {
    HullOptions o = options;
    if (options.progress)
      o.progress = [&options, done_before, directions](double f) { options.progress((done_before + f) / directions); };
    return o;
  };
  if (options.outer) build_hull_direction(h.original_, direction_options(0), h.outer_stats_, h.outer_, h.outer_changed_);
  if (options.inner) {
    // Inner hulls: the outer construction on the reversed mesh; face ids are unchanged by the
    // flip, so the records apply to the original's face list as they are.
    RawMesh reversed = h.original_;
    flip_orientation(reversed);
    build_hull_direction(reversed, direction_options(options.outer ? 1 : 0), h.inner_stats_, h.inner_, h.inner_changed_);
  }
  if (options.progress) options.progress(1.0);
  h.positions_ = h.original_.positions;
  h.triangles_ = h.original_.triangles;
  h.alive_.assign(h.original_.face_count(), 1);
  h.live_faces_ = h.original_.face_count();
  return h;
}

ProgressiveHull ProgressiveHull::join(ProgressiveHull outer, ProgressiveHull inner) {
  if (outer.original_.positions != inner.original_.positions || outer.original_.triangles != inner.original_.triangles)
    throw InputError("cannot join the hull sequences of two different originals (" +
                     std::to_string(outer.original_.face_count()) + " and " + std::to_string(inner.original_.face_count()) +
                     " faces, or the same count with other positions or triangles)");
  ProgressiveHull h;
  h.original_ = std::move(outer.original_);
  h.outer_ = std::move(outer.outer_);
  h.outer_changed_ = std::move(outer.outer_changed_);
  h.outer_stats_ = outer.outer_stats_;
  h.inner_ = std::move(inner.inner_);
  h.inner_changed_ = std::move(inner.inner_changed_);
  h.inner_stats_ = inner.inner_stats_;
  h.positions_ = h.original_.positions;
  h.triangles_ = h.original_.triangles;
  h.alive_.assign(h.original_.face_count(), 1);
  h.live_faces_ = h.original_.face_count();
  return h;
}

static std::size_t removed_count(const CollapseRecord& r) {
  return (r.removed[0] != UINT32_MAX) + (r.removed[1] != UINT32_MAX);
}

std::size_t ProgressiveHull::faces_at_level(int level) const {
  std::size_t faces = original_.face_count();
  const auto& recs = level >= 0 ? outer_ : inner_;
  const std::size_t n = static_cast<std::size_t>(level >= 0 ? level : -level);
  for (std::size_t i = 0; i < n && i < recs.size(); ++i) faces -= removed_count(recs[i]);
  return faces;
}

int ProgressiveHull::level_for_faces(std::size_t faces, bool inner) const {
  const auto& recs = inner ? inner_ : outer_;
  std::size_t f = original_.face_count();
  int level = 0;
  for (std::size_t i = 0; i < recs.size() && f > faces; ++i) {
    f -= removed_count(recs[i]);
    level = static_cast<int>(i + 1);
  }
  return inner ? -level : level;
}

void ProgressiveHull::apply(const CollapseRecord& r, const std::vector<std::uint32_t>& changed, bool forward) {
  for (std::uint32_t f : r.removed)
    if (f != UINT32_MAX) {
      alive_[f] = forward ? 0 : 1;
      live_faces_ += forward ? -1 : 1;
    }
  const std::uint32_t old_v = forward ? r.from : r.to, new_v = forward ? r.to : r.from;
  for (std::uint32_t i = r.changed_begin; i < r.changed_end; ++i) {
    std::uint32_t* t = &triangles_[3 * static_cast<std::size_t>(changed[i])];
    for (int k = 0; k < 3; ++k)
      if (t[k] == old_v) t[k] = new_v;
  }
  const double* p = forward ? r.new_position : r.old_position;
  std::memcpy(&positions_[3 * static_cast<std::size_t>(r.to)], p, 3 * sizeof(double));
}

void ProgressiveHull::set_level(int level) {
  level = std::max(min_level(), std::min(max_level(), level));
  while (level_ != level) {
    if (level_ > 0 && level < level_) {
      --level_;
      apply(outer_[level_], outer_changed_, false);
    } else if (level_ < 0 && level > level_) {
      ++level_;
      apply(inner_[-level_], inner_changed_, false);
    } else if (level > level_) {
      apply(outer_[level_], outer_changed_, true);
      ++level_;
    } else {
      apply(inner_[-level_], inner_changed_, true);
      --level_;
    }
  }
}

RawMesh ProgressiveHull::mesh() const {
  // Vertices keep the original's order (level 0 reproduces the original exactly).
  RawMesh out;
  const std::size_t nv = positions_.size() / 3;
  std::vector<std::uint32_t> remap(nv, UINT32_MAX);
  for (std::size_t f = 0; f < alive_.size(); ++f)
    if (alive_[f])
      for (int k = 0; k < 3; ++k) remap[triangles_[3 * f + k]] = 0;
  std::uint32_t next = 0;
  for (std::size_t v = 0; v < nv; ++v)
    if (remap[v] == 0) {
      remap[v] = next++;
      out.positions.insert(out.positions.end(), &positions_[3 * v], &positions_[3 * v] + 3);
    }
  out.triangles.reserve(3 * live_faces_);
  for (std::size_t f = 0; f < alive_.size(); ++f)
    if (alive_[f])
      for (int k = 0; k < 3; ++k) out.triangles.push_back(remap[triangles_[3 * f + k]]);
  return out;
}

namespace {
const char kMagic[8] = {'S', 'C', 'P', 'H', 'U', 'L', 'L', '1'};

template <class T>
void put_vec(std::string& s, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  s.append(reinterpret_cast<const char*>(&n), 8);
  s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T>
std::vector<T> get_vec(std::string_view s, std::size_t& at, const std::string& what) {
  std::uint64_t n = 0;
  if (s.size() < 8 || at > s.size() - 8) throw InputError(what + ": truncated progressive hull file");
  std::memcpy(&n, s.data() + at, 8);
  at += 8;
  if (n > (s.size() - at) / sizeof(T)) throw InputError(what + ": truncated progressive hull file");
  std::vector<T> v(n);
  if (n) std::memcpy(v.data(), s.data() + at, n * sizeof(T));
  at += n * sizeof(T);
  return v;
}
}  // namespace

std::string ProgressiveHull::to_bytes() const {
  std::string s(kMagic, 8);
  put_vec(s, original_.positions);
  put_vec(s, original_.triangles);
  put_vec(s, outer_);
  put_vec(s, outer_changed_);
  put_vec(s, inner_);
  put_vec(s, inner_changed_);
  return s;
}

void ProgressiveHull::save(const std::string& path) const { write_text_atomically(path, to_bytes()); }

ProgressiveHull ProgressiveHull::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open for reading");
  const std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return from_bytes(s, path);
}

ProgressiveHull ProgressiveHull::from_bytes(std::string_view s, const std::string& what) {
  if (s.size() < 8 || std::memcmp(s.data(), kMagic, 8) != 0)
    throw InputError(what + ": not a silclip progressive hull file");
  ProgressiveHull h;
  std::size_t at = 8;
  h.original_.positions = get_vec<double>(s, at, what);
  h.original_.triangles = get_vec<std::uint32_t>(s, at, what);
  h.outer_ = get_vec<CollapseRecord>(s, at, what);
  h.outer_changed_ = get_vec<std::uint32_t>(s, at, what);
  h.inner_ = get_vec<CollapseRecord>(s, at, what);
  h.inner_changed_ = get_vec<std::uint32_t>(s, at, what);
  if (at != s.size()) throw InputError(what + ": corrupt progressive hull file (bytes after the records)");
  // Every index must be in range before any record is applied.
  const std::size_t nv = h.original_.vertex_count(), nf = h.original_.face_count();
  if (h.original_.positions.size() % 3 || h.original_.triangles.size() % 3)
    throw InputError(what + ": corrupt progressive hull file");
  for (std::uint32_t v : h.original_.triangles)
    if (v >= nv) throw InputError(what + ": corrupt progressive hull file (face index)");
  for (auto* pair : {&h.outer_, &h.inner_}) {
    const auto& changed = pair == &h.outer_ ? h.outer_changed_ : h.inner_changed_;
    // A face is removed at most once along a direction, so the live face count never wraps.
    std::vector<std::uint8_t> removed(nf, 0);
    for (const auto& r : *pair) {
      if (r.from >= nv || r.to >= nv || r.changed_begin > r.changed_end || r.changed_end > changed.size() ||
          (r.removed[0] != UINT32_MAX && r.removed[0] >= nf) || (r.removed[1] != UINT32_MAX && r.removed[1] >= nf))
        throw InputError(what + ": corrupt progressive hull file (record)");
      for (std::uint32_t f : r.removed)
        if (f != UINT32_MAX && removed[f]++)
          throw InputError(what + ": corrupt progressive hull file (a face removed twice)");
    }
    for (std::uint32_t f : changed)
      if (f >= nf) throw InputError(what + ": corrupt progressive hull file (face id)");
  }
  h.positions_ = h.original_.positions;
  h.triangles_ = h.original_.triangles;
  h.alive_.assign(nf, 1);
  h.live_faces_ = nf;
  return h;
}

void ProgressiveHull::set_stats(const HullBuildStats& outer, const HullBuildStats& inner) {
  outer_stats_ = outer;
  inner_stats_ = inner;
}

RawMesh outer_hull_mesh(const RawMesh& original, std::size_t faces) {
  if (faces >= original.face_count()) return original;
  HullOptions o;
  o.target_faces = faces;
  o.outer = true;
  o.inner = false;
  ProgressiveHull h = ProgressiveHull::build(original, o);
  h.set_level(h.level_for_faces(faces, false));
  return h.mesh();
}

std::string ProgressiveHull::why_stopped(bool inner, std::size_t asked) const {
  const int end = inner ? min_level() : max_level();
  const std::size_t coarsest = faces_at_level(end);
  if (coarsest <= asked) return "";
  const HullRefusals& r = (inner ? inner_stats_ : outer_stats_).refused;
  std::string why;
  auto add = [&](std::size_t n, const char* what) {
    if (n == 0) return;
    why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(r.link_condition, "by the link condition");
  add(r.infeasible, "with no position enclosing the neighbourhood (infeasible program)");
  add(r.box_limited, "with the position only bounded by its box");
  add(r.rounding, "by rounding");
  add(r.degenerate, "as degenerate");
  add(r.intersection, "as making intersecting faces");
  add(r.valence + r.normal_change, "by a quality guard");
  return std::string("the ") + (inner ? "inner" : "outer") + " sequence stopped at " + std::to_string(coarsest) +
         " faces, above the " + std::to_string(asked) + " it was built towards: every edge left could not collapse " +
         "(" + (why.empty() ? "none was left" : "refusals: " + why) + ")";
}

}  // namespace silclip
