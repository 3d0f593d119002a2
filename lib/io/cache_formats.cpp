#include "io/cache_formats.h"

#include <algorithm>

#include "core/input_error.h"
#include "io/cached_preprocessing.h"

namespace silclip {

[[noreturn]] void ByteReader::fail(const char* what, const char* why) {
  throw InputError(std::string("cache entry: ") + why + " (" + what + ")");
}

std::string ByteReader::str(const char* what) {
  const std::uint64_t n = u64(what);
  if (n > s_.size() - at_) fail(what, "string beyond the entry's end");
  std::string out(s_.substr(at_, static_cast<std::size_t>(n)));
  at_ += static_cast<std::size_t>(n);
  return out;
}

void ByteReader::expect_end(const char* what) const {
  if (at_ != s_.size()) fail(what, "bytes after the payload");
}

namespace {

// Each payload starts with its own tag, so bytes of one kind are never decoded as another.
constexpr std::uint64_t kMeshTag = 0x48534d4c43534953ull;    // "SISCLMSH"
constexpr std::uint64_t kHullTag = 0x4c4c48554c435349ull;    // "ISCLUHLL"
constexpr std::uint64_t kForestTag = 0x54535246434c5349ull;  // "ISLCFRST"
constexpr std::uint64_t kLadderTag = 0x5244444c434c5349ull;  // "ISLCLDDR"
constexpr std::uint64_t kBakeTag = 0x454b4142434c5349ull;    // "ISLCBAKE"

void expect_tag(ByteReader& r, std::uint64_t tag, const char* what) {
  if (r.u64(what) != tag) ByteReader::fail(what, "not this kind of payload");
}

void check(bool ok, const char* what, const char* why) {
  if (!ok) ByteReader::fail(what, why);
}

// Products of counts from the input, without overflow: false when a * b would exceed max.
bool product_at_most(std::uint64_t a, std::uint64_t b, std::uint64_t max) { return b == 0 || a <= max / b; }

bool indices_below(const std::vector<std::uint32_t>& v, std::size_t n) {
  return std::all_of(v.begin(), v.end(), [n](std::uint32_t x) { return x < n; });
}

void encode_clean_report(ByteWriter& w, const CleanReport& c) {
  w.u64(c.input_vertices);
  w.u64(c.input_faces);
  w.u64(c.unreferenced_vertices_removed);
  w.u64(c.vertices_welded);
  w.u64(c.degenerate_faces_removed);
}

CleanReport decode_clean_report(ByteReader& r) {
  CleanReport c;
  c.input_vertices = r.size("clean report");
  c.input_faces = r.size("clean report");
  c.unreferenced_vertices_removed = r.size("clean report");
  c.vertices_welded = r.size("clean report");
  c.degenerate_faces_removed = r.size("clean report");
  return c;
}

void encode_topology(ByteWriter& w, const TopologyReport& t) {
  for (std::size_t v : {t.vertices, t.faces, t.edges, t.boundary_edges, t.non_manifold_edges, t.misoriented_edges,
                        t.non_manifold_vertices, t.components})
    w.u64(v);
  w.pod(t.euler_characteristic);
  w.pod(t.genus);
  w.u64(t.boundary_loops.size());
  for (const auto& loop : t.boundary_loops) w.vec(loop);
  w.str(t.first_non_manifold_edge);
  w.str(t.first_misoriented_edge);
  w.str(t.first_non_manifold_vertex);
}

TopologyReport decode_topology(ByteReader& r, std::size_t vertex_count) {
  TopologyReport t;
  for (std::size_t* v : {&t.vertices, &t.faces, &t.edges, &t.boundary_edges, &t.non_manifold_edges,
                         &t.misoriented_edges, &t.non_manifold_vertices, &t.components})
    *v = r.size("topology");
  t.euler_characteristic = r.pod<long long>("topology");
  t.genus = r.pod<long long>("topology");
  const std::uint64_t loops = r.u64("boundary loops");
  // Each loop takes at least its 8-byte count: a count beyond that is refused before reserving.
  check(loops <= r.rest().size() / 8, "boundary loops", "count beyond the entry's end");
  t.boundary_loops.reserve(static_cast<std::size_t>(loops));
  for (std::uint64_t i = 0; i < loops; ++i) {
    t.boundary_loops.push_back(r.vec<std::uint32_t>("boundary loop"));
    check(indices_below(t.boundary_loops.back(), vertex_count), "boundary loop", "vertex index out of range");
  }
  t.first_non_manifold_edge = r.str("topology");
  t.first_misoriented_edge = r.str("topology");
  t.first_non_manifold_vertex = r.str("topology");
  return t;
}

}  // namespace

// --- RawMesh and the loaded mesh ---------------------------------------------------------

void encode_raw_mesh(ByteWriter& w, const RawMesh& m) {
  w.vec(m.positions);
  w.vec(m.triangles);
  w.vec(m.colors);
  w.vec(m.corner_texcoords);
  w.vec(m.corner_normals);
  w.str(m.texture_path);
  w.pod(static_cast<std::int32_t>(m.texture.width));
  w.pod(static_cast<std::int32_t>(m.texture.height));
  w.pod(static_cast<std::int32_t>(m.texture.channels));
  w.vec(m.texture.pixels);
  w.u64(m.polygons_triangulated);
}

RawMesh decode_raw_mesh(ByteReader& r) {
  RawMesh m;
  m.positions = r.vec<double>("mesh positions");
  m.triangles = r.vec<std::uint32_t>("mesh triangles");
  m.colors = r.vec<float>("mesh colours");
  m.corner_texcoords = r.vec<float>("mesh texture coordinates");
  m.corner_normals = r.vec<float>("mesh corner normals");
  m.texture_path = r.str("mesh texture path");
  m.texture.width = r.pod<std::int32_t>("mesh texture");
  m.texture.height = r.pod<std::int32_t>("mesh texture");
  m.texture.channels = r.pod<std::int32_t>("mesh texture");
  m.texture.pixels = r.vec<std::uint8_t>("mesh texture pixels");
  m.polygons_triangulated = r.size("mesh");
  const std::size_t nv = m.vertex_count(), nf = m.face_count();
  check(m.positions.size() % 3 == 0 && m.triangles.size() % 3 == 0, "mesh", "arrays not in threes");
  check(indices_below(m.triangles, nv), "mesh triangles", "vertex index out of range");
  check(m.colors.empty() || m.colors.size() == 4 * nv, "mesh colours", "not four per vertex");
  check(m.corner_texcoords.empty() || m.corner_texcoords.size() == 6 * nf, "mesh texture coordinates",
        "not six per face");
  check(m.corner_normals.empty() || m.corner_normals.size() == 9 * nf, "mesh corner normals", "not nine per face");
  const TextureImage& t = m.texture;
  if (t.pixels.empty()) {
    check(t.width >= 0 && t.height >= 0 && t.channels >= 0, "mesh texture", "negative size");
  } else {
    check(t.width > 0 && t.height > 0 && t.channels >= 1 && t.channels <= 4, "mesh texture", "bad size");
    check(product_at_most(std::uint64_t(t.width), std::uint64_t(t.height), UINT64_MAX / 4) &&
              std::uint64_t(t.width) * std::uint64_t(t.height) * std::uint64_t(t.channels) == t.pixels.size(),
          "mesh texture", "pixels do not match its size");
  }
  return m;
}

std::string encode_loaded_mesh(const LoadedMesh& lm) {
  ByteWriter w;
  w.u64(kMeshTag);
  encode_raw_mesh(w, lm.mesh);
  const MeshReport& rep = lm.report;
  w.str(rep.source);
  encode_clean_report(w, rep.clean);
  w.u64(rep.polygons_triangulated);
  w.u64(rep.holes_closed);
  w.u64(rep.faces_added);
  w.u64(rep.vertices_split);
  std::vector<std::uint64_t> loops(rep.input_boundary_loop_lengths.begin(), rep.input_boundary_loop_lengths.end());
  w.vec(loops);
  w.pod(static_cast<std::uint8_t>(rep.flipped));
  encode_topology(w, rep.topology);
  w.pod(rep.bbox.min);
  w.pod(rep.bbox.max);
  w.f64(rep.volume);
  w.f64(rep.area);
  w.f64(rep.time_s);
  w.u64(rep.notices.size());
  for (const auto& n : rep.notices) w.str(n);
  return std::move(w.bytes());
}

LoadedMesh decode_loaded_mesh(std::string_view bytes) {
  ByteReader r(bytes);
  expect_tag(r, kMeshTag, "loaded mesh");
  LoadedMesh lm;
  lm.mesh = decode_raw_mesh(r);
  MeshReport& rep = lm.report;
  rep.source = r.str("mesh report");
  rep.clean = decode_clean_report(r);
  rep.polygons_triangulated = r.size("mesh report");
  rep.holes_closed = r.size("mesh report");
  rep.faces_added = r.size("mesh report");
  rep.vertices_split = r.size("mesh report");
  const auto loops = r.vec<std::uint64_t>("boundary loop lengths");
  rep.input_boundary_loop_lengths.assign(loops.begin(), loops.end());
  const std::uint8_t flipped = r.pod<std::uint8_t>("mesh report");
  check(flipped <= 1, "mesh report", "not a flag");
  rep.flipped = flipped != 0;
  rep.topology = decode_topology(r, lm.mesh.vertex_count());
  rep.bbox.min = r.pod<std::array<double, 3>>("bounding box");
  rep.bbox.max = r.pod<std::array<double, 3>>("bounding box");
  rep.volume = r.f64("mesh report");
  rep.area = r.f64("mesh report");
  rep.time_s = r.f64("mesh report");
  const std::uint64_t notices = r.u64("notices");
  check(notices <= r.rest().size() / 8, "notices", "count beyond the entry's end");
  for (std::uint64_t i = 0; i < notices; ++i) rep.notices.push_back(r.str("notice"));
  r.expect_end("loaded mesh");
  return lm;
}

// --- the progressive hull ----------------------------------------------------------------

namespace {

void encode_hull_stats(ByteWriter& w, const HullBuildStats& s) {
  const HullRefusals& f = s.refused;
  for (std::size_t v : {s.collapses, s.evaluations, f.link_condition, f.infeasible, f.box_limited, f.rounding,
                        f.degenerate, f.intersection, f.valence, f.normal_change})
    w.u64(v);
  w.f64(s.time_s);
}

HullBuildStats decode_hull_stats(ByteReader& r) {
  HullBuildStats s;
  HullRefusals& f = s.refused;
  for (std::size_t* v : {&s.collapses, &s.evaluations, &f.link_condition, &f.infeasible, &f.box_limited,
                         &f.rounding, &f.degenerate, &f.intersection, &f.valence, &f.normal_change})
    *v = r.size("hull statistics");
  s.time_s = r.f64("hull statistics");
  return s;
}

}  // namespace

std::string encode_progressive_hull(const ProgressiveHull& hull) {
  ByteWriter w;
  w.u64(kHullTag);
  encode_hull_stats(w, hull.outer_stats());
  encode_hull_stats(w, hull.inner_stats());
  w.raw(hull.to_bytes());  // the rest of the payload: the save() format
  return std::move(w.bytes());
}

ProgressiveHull decode_progressive_hull(std::string_view bytes) {
  ByteReader r(bytes);
  expect_tag(r, kHullTag, "progressive hull");
  const HullBuildStats outer = decode_hull_stats(r), inner = decode_hull_stats(r);
  ProgressiveHull hull = ProgressiveHull::from_bytes(r.rest(), "cache entry");
  hull.set_stats(outer, inner);
  return hull;
}

// --- the forest --------------------------------------------------------------------------

void encode_silhouette_mesh(ByteWriter& w, const SilhouetteMesh& m) {
  w.pod(m.centre);
  w.f64(m.radius);
  w.u64(m.vertex_count);
  w.vec(m.planes);
  w.vec(m.edge_faces);
  w.vec(m.edge_vertices);
  w.u64(m.degenerate_faces);
}

SilhouetteMesh decode_silhouette_mesh(ByteReader& r) {
  SilhouetteMesh m;
  const auto centre = r.pod<std::array<double, 3>>("silhouette mesh");
  std::copy(centre.begin(), centre.end(), m.centre);
  m.radius = r.f64("silhouette mesh");
  m.vertex_count = r.size("silhouette mesh");
  m.planes = r.vec<float>("silhouette mesh planes");
  m.edge_faces = r.vec<std::uint32_t>("silhouette mesh edges");
  m.edge_vertices = r.vec<std::uint32_t>("silhouette mesh edges");
  m.degenerate_faces = r.size("silhouette mesh");
  check(m.planes.size() % 4 == 0, "silhouette mesh planes", "not four per face");
  check(m.edge_faces.size() % 2 == 0 && m.edge_faces.size() == m.edge_vertices.size(), "silhouette mesh edges",
        "not two faces and two vertices per edge");
  check(indices_below(m.edge_faces, m.face_count()), "silhouette mesh edges", "face index out of range");
  check(indices_below(m.edge_vertices, m.vertex_count), "silhouette mesh edges", "vertex index out of range");
  check(m.degenerate_faces <= m.face_count(), "silhouette mesh", "more degenerate faces than faces");
  return m;
}

void encode_flat_forest(ByteWriter& w, const FlatForest& f) {
  w.vec(f.stream);
  w.vec(f.edge_vertices);
  for (std::size_t v : {f.nodes, f.edges, f.roots, f.nodes_without_cones, f.max_depth}) w.u64(v);
  w.f64(f.cones_s);
}

FlatForest decode_flat_forest(ByteReader& r, std::size_t vertex_count) {
  FlatForest f;
  f.stream = r.vec<StreamUnit>("forest stream");
  f.edge_vertices = r.vec<std::uint32_t>("forest edge vertices");
  for (std::size_t* v : {&f.nodes, &f.edges, &f.roots, &f.nodes_without_cones, &f.max_depth}) *v = r.size("forest");
  f.cones_s = r.f64("forest");
  check(f.edge_vertices.size() % 2 == 0, "forest edge vertices", "not two per lane");
  check(indices_below(f.edge_vertices, vertex_count), "forest edge vertices", "vertex index out of range");
  // The records, walked as the traversal walks them: each whole inside the stream, its lanes
  // inside the lane arrays, and every skip landing on a later record or the stream's end.
  const std::size_t units = f.stream.size(), lanes = f.edge_vertices.size() / 2;
  std::vector<std::uint8_t> record_at(units + 1, 0);
  std::size_t nodes = 0, edges = 0;
  for (std::size_t u = 0; u < units;) {
    check(units - u >= 3, "forest stream", "a node record cut off");
    const StreamNode& n = f.node_at(u);
    const std::size_t groups = edge_groups(n.edge_count);
    check(n.edge_count <= 4 * ((units - u - 3) / 8) && groups <= (units - u - 3) / 8, "forest stream",
          "edge groups beyond the stream's end");
    check(std::size_t{n.first_edge} <= lanes && kGroupLanes * groups <= lanes - n.first_edge, "forest stream",
          "lanes out of range");
    // A group's unused lanes hold the plane (0, 0, 0, 0), never front-facing, so a traversal
    // writes at most `edges` silhouette edges (the buffer its callers allocate).
    if (n.edge_count % kGroupLanes) {
      const StreamEdgeGroup& last = *reinterpret_cast<const StreamEdgeGroup*>(&f.stream[u + 3 + 8 * (groups - 1)]);
      for (std::uint32_t q = n.edge_count % kGroupLanes; q < kGroupLanes; ++q)
        for (int k = 0; k < 4; ++k)
          check(last.left[k][q] == 0.0f && last.right[k][q] == 0.0f, "forest stream", "a padding lane with a plane");
    }
    record_at[u] = 1;
    ++nodes;
    edges += n.edge_count;
    u += 3 + 8 * groups;
  }
  record_at[units] = 1;
  for (std::size_t u = 0; u < units; u = f.next_record(u)) {
    const std::uint32_t skip = f.node_at(u).skip;
    check(skip > u && skip <= units && record_at[skip], "forest stream", "a skip off the records");
  }
  check(nodes == f.nodes && edges == f.edges, "forest", "counts do not match the stream");
  check(f.roots <= f.nodes && f.nodes_without_cones <= f.nodes && f.max_depth <= f.nodes, "forest",
        "counts out of range");
  return f;
}

void encode_frustum_bounds(ByteWriter& w, const FrustumBounds& b) {
  w.vec(b.nodes);
  w.vec(b.group_spheres);
  w.vec(b.chunks);
  w.f64(b.extent);
}

FrustumBounds decode_frustum_bounds(ByteReader& r, const FlatForest& forest) {
  FrustumBounds b;
  b.nodes = r.vec<FrustumNodeBounds>("frustum bounds");
  b.group_spheres = r.vec<float>("frustum bounds");
  b.chunks = r.vec<FrustumChunkBounds>("frustum bounds");
  b.extent = r.f64("frustum bounds");
  const std::size_t n = b.nodes.size();
  check(n == forest.nodes && b.group_spheres.size() == forest.edge_vertices.size() / 2, "frustum bounds",
        "not this forest's");
  // Node i's record is the i-th of the stream, with the stream's lanes; its subtree inside the list.
  std::size_t u = 0;
  for (std::size_t i = 0; i < n; ++i, u = forest.next_record(u)) {
    const FrustumNodeBounds& nb = b.nodes[i];
    const StreamNode& sn = forest.node_at(u);
    check(nb.unit == u && nb.first_edge == sn.first_edge && nb.edge_count == sn.edge_count, "frustum bounds",
          "a node's record is not the stream's");
    check(nb.subtree_nodes >= 1 && nb.subtree_nodes <= n - i, "frustum bounds", "a subtree beyond the nodes");
  }
  std::size_t next = 0;
  for (const FrustumChunkBounds& c : b.chunks) {
    check(c.first_node == next && c.nodes <= n - next, "frustum bounds", "chunks do not cover the nodes in order");
    next += c.nodes;
  }
  check(b.chunks.empty() || next == n, "frustum bounds", "chunks do not cover the nodes");
  return b;
}

std::string encode_forest_parts(const ForestParts& p) {
  ByteWriter w;
  w.u64(kForestTag);
  encode_silhouette_mesh(w, p.mesh);
  encode_flat_forest(w, p.forest);
  encode_frustum_bounds(w, p.bounds);
  const ForestBuildStats& st = p.stats;
  for (std::size_t v : {st.leaves, st.parents, st.adoptions, st.merges, st.heap_pushes, st.stale_pops,
                        st.exact_evaluations})
    w.u64(v);
  w.f64(st.predicted_cost_leaves);
  w.f64(st.predicted_cost);
  w.f64(st.build_s);
  w.vec(p.chunk_roots);
  return std::move(w.bytes());
}

ForestParts decode_forest_parts(std::string_view bytes) {
  ByteReader r(bytes);
  expect_tag(r, kForestTag, "forest");
  ForestParts p;
  p.mesh = decode_silhouette_mesh(r);
  p.forest = decode_flat_forest(r, p.mesh.vertex_count);
  check(p.forest.edges == p.mesh.edge_count(), "forest", "not the silhouette mesh's edges");
  p.bounds = decode_frustum_bounds(r, p.forest);
  ForestBuildStats& st = p.stats;
  for (std::size_t* v : {&st.leaves, &st.parents, &st.adoptions, &st.merges, &st.heap_pushes, &st.stale_pops,
                         &st.exact_evaluations})
    *v = r.size("forest statistics");
  st.predicted_cost_leaves = r.f64("forest statistics");
  st.predicted_cost = r.f64("forest statistics");
  st.build_s = r.f64("forest statistics");
  p.chunk_roots = r.vec<std::uint32_t>("forest chunks");
  // C + 1 root offsets, non-decreasing from 0 to the roots, one chunk record each (or none at all).
  if (!p.chunk_roots.empty()) {
    check(p.chunk_roots.size() >= 2 && p.chunk_roots.front() == 0 && p.chunk_roots.back() == p.forest.roots &&
              std::is_sorted(p.chunk_roots.begin(), p.chunk_roots.end()) &&
              (p.bounds.chunks.empty() || p.bounds.chunks.size() == p.chunk_roots.size() - 1),
          "forest chunks", "root offsets out of range");
  }
  r.expect_end("forest");
  return p;
}

// --- the silhouette ladder ---------------------------------------------------------------

std::string encode_silhouette_ladder(const SilhouetteLadder& ladder) {
  ByteWriter w;
  w.u64(kLadderTag);
  w.str(ladder.note);
  w.pod(ladder.centre);
  w.f64(ladder.radius);
  w.u64(ladder.levels.size());
  for (const SilhouetteLevel& l : ladder.levels) {
    w.pod(static_cast<std::int64_t>(l.hull_level));
    w.u64(l.faces);
    w.f64(l.deviation);
    encode_raw_mesh(w, l.mesh);
    encode_silhouette_mesh(w, l.silhouette_mesh);
    encode_flat_forest(w, l.forest);
  }
  return std::move(w.bytes());
}

SilhouetteLadder decode_silhouette_ladder(std::string_view bytes) {
  ByteReader r(bytes);
  expect_tag(r, kLadderTag, "ladder");
  SilhouetteLadder ladder;
  ladder.note = r.str("ladder");
  const auto centre = r.pod<std::array<double, 3>>("ladder");
  std::copy(centre.begin(), centre.end(), ladder.centre);
  ladder.radius = r.f64("ladder");
  const std::uint64_t levels = r.u64("ladder levels");
  check(levels <= r.rest().size() / 24, "ladder levels", "count beyond the entry's end");
  for (std::uint64_t i = 0; i < levels; ++i) {
    SilhouetteLevel l;
    const std::int64_t level = r.pod<std::int64_t>("ladder level");
    check(level >= 0 && level <= INT32_MAX, "ladder level", "hull level out of range");
    l.hull_level = static_cast<int>(level);
    l.faces = r.size("ladder level");
    l.deviation = r.f64("ladder level");
    l.mesh = decode_raw_mesh(r);
    l.silhouette_mesh = decode_silhouette_mesh(r);
    l.forest = decode_flat_forest(r, l.silhouette_mesh.vertex_count);
    if (i > 0) {
      check(l.faces == l.mesh.face_count() && l.silhouette_mesh.face_count() == l.faces &&
                l.silhouette_mesh.vertex_count == l.mesh.vertex_count() &&
                l.forest.edges == l.silhouette_mesh.edge_count(),
            "ladder level", "its mesh, silhouette mesh and forest do not agree");
      check(l.faces < ladder.levels.back().faces, "ladder level", "faces not decreasing");
    }
    ladder.levels.push_back(std::move(l));
  }
  r.expect_end("ladder");
  return ladder;
}

// --- the bake ----------------------------------------------------------------------------

std::string encode_bake_result(const BakeResult& b) {
  ByteWriter w;
  w.u64(kBakeTag);
  const AtlasLayout& a = b.layout;
  for (int v : {a.width, a.height, a.leg, a.gutter, a.columns, a.rows, a.diagonal_offset, a.mip_exact_levels})
    w.pod(static_cast<std::int32_t>(v));
  w.vec(a.corners_texel);
  w.vec(a.corners_uv);
  w.vec(a.cell);
  w.vec(a.half);
  w.vec(a.cell_faces);
  w.vec(b.normal_map);
  w.vec(b.color_map);
  w.vec(b.debug_map);
  w.vec(b.normals);
  w.vec(b.positions);
  for (std::size_t v : {b.texels, b.rays, b.fallback_texels, b.inside_texels, b.discontinuities}) w.u64(v);
  w.f64(b.fallback_fraction);
  w.f64(b.time_s);
  w.f64(b.sample_s);
  return std::move(w.bytes());
}

BakeResult decode_bake_result(std::string_view bytes) {
  ByteReader r(bytes);
  expect_tag(r, kBakeTag, "bake");
  BakeResult b;
  AtlasLayout& a = b.layout;
  for (int* v : {&a.width, &a.height, &a.leg, &a.gutter, &a.columns, &a.rows, &a.diagonal_offset,
                 &a.mip_exact_levels})
    *v = r.pod<std::int32_t>("atlas layout");
  a.corners_texel = r.vec<float>("atlas layout");
  a.corners_uv = r.vec<float>("atlas layout");
  a.cell = r.vec<std::uint32_t>("atlas layout");
  a.half = r.vec<std::uint8_t>("atlas layout");
  a.cell_faces = r.vec<std::uint32_t>("atlas layout");
  b.normal_map = r.vec<std::uint8_t>("normal map");
  b.color_map = r.vec<std::uint8_t>("colour map");
  b.debug_map = r.vec<std::uint8_t>("debug map");
  b.normals = r.vec<float>("bake normals");
  b.positions = r.vec<float>("bake positions");
  for (std::size_t* v : {&b.texels, &b.rays, &b.fallback_texels, &b.inside_texels, &b.discontinuities})
    *v = r.size("bake");
  b.fallback_fraction = r.f64("bake");
  b.time_s = r.f64("bake");
  b.sample_s = r.f64("bake");
  r.expect_end("bake");
  check(a.width >= 0 && a.height >= 0 && a.width <= kMaxAtlasSide && a.height <= kMaxAtlasSide, "atlas layout",
        "image size out of range");
  check(a.leg >= 0 && a.gutter >= 0 && a.columns >= 0 && a.rows >= 0 && a.diagonal_offset >= 0 &&
            a.mip_exact_levels >= 0 && a.columns <= kMaxAtlasSide && a.rows <= kMaxAtlasSide,
        "atlas layout", "a negative or too large size");
  const std::size_t faces = a.half.size(), texels = std::size_t(a.width) * std::size_t(a.height);
  const std::size_t cells = std::size_t(a.columns) * std::size_t(a.rows);
  check(a.corners_texel.size() == 6 * faces && a.corners_uv.size() == 6 * faces && a.cell.size() == 2 * faces &&
            a.cell_faces.size() == 2 * cells,
        "atlas layout", "arrays do not agree in size");
  check(std::all_of(a.half.begin(), a.half.end(), [](std::uint8_t h) { return h <= 1; }), "atlas layout",
        "a half that is not 0 or 1");
  for (std::size_t f = 0; f < faces; ++f)
    check(a.cell[2 * f] < std::uint32_t(a.columns) && a.cell[2 * f + 1] < std::uint32_t(a.rows), "atlas layout",
          "a cell outside the grid");
  for (std::uint32_t f : a.cell_faces) check(f == kNoAtlasFace || f < faces, "atlas layout", "face out of range");
  check(b.normal_map.size() == 4 * texels && b.debug_map.size() == 4 * texels &&
            (b.color_map.empty() || b.color_map.size() == 4 * texels),
        "bake maps", "not four bytes per texel");
  check(b.normals.size() == 3 * texels && b.positions.size() == 3 * texels, "bake", "not three floats per texel");
  return b;
}

}  // namespace silclip
