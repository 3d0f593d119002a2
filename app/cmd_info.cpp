// silclip info: counts and validation of one mesh.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "json_output.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "mesh/self_intersections.h"

namespace silclip {

const char* const kInfoHelp =
    "usage: silclip info MODEL [--close-holes] [--split-vertices] [--weld-epsilon E] [--json]\n"
    "\n"
    "Reads MODEL (a .obj .ply .off .stl .gltf .glb file, or builtin:knot, builtin:holes3,\n"
    "builtin:sphere[?level=N]), cleans it and reports counts and validation: vertices, faces,\n"
    "edges, boundary loops and their lengths, components, genus, closed, oriented, manifold,\n"
    "the faces and vertices cleaning removed, volume and bounding box.\n"
    "\n"
    "  --close-holes      close each boundary loop with a fan around its centroid\n"
    "  --split-vertices   give each fan of faces at a non-manifold vertex its own vertex\n"
    "  --weld-epsilon E   also weld vertices closer than E x bounding-box diagonal (default 0:\n"
    "                     exactly coincident vertices only)\n"
    "  --json             print one JSON object on stdout instead of the text report\n"
    "\n"
    "Exit status 2 with one line on stderr when MODEL is unusable (missing, unreadable,\n"
    "non-manifold, inconsistently oriented, ...).\n";

int cmd_info(const Args& argv) {
  const CliArgs a = parse_model_args("info", argv,
                                     {{"--close-holes", false}, {"--json", false}, {"--weld-epsilon", true}, {"--split-vertices", false}});
  LoadOptions opt;
  opt.close_holes = a.flag("--close-holes");
  opt.split_vertices = a.flag("--split-vertices");
  opt.weld_epsilon = a.number("--weld-epsilon", 0.0, 0.0, 0.1);
  opt.decode_textures = false;  // info reports a texture, it never uses its pixels
  const LoadedMesh lm = load_mesh(a.positional[0], opt);
  const MeshReport& r = lm.report;
  const TopologyReport& t = r.topology;
  for (const auto& n : r.notices) std::fprintf(stderr, "silclip: %s\n", n.c_str());

  nlohmann::ordered_json j;
  j["model"] = r.source;
  j["vertices"] = t.vertices;
  j["faces"] = t.faces;
  j["edges"] = t.edges;
  j["boundary_loops"] = t.boundary_loops.size();
  j["boundary_loop_lengths"] = t.boundary_loop_lengths();
  j["boundary_edges"] = t.boundary_edges;
  j["components"] = t.components;
  j["genus"] = t.genus;
  j["euler_characteristic"] = t.euler_characteristic;
  j["closed"] = t.closed();
  j["oriented"] = t.oriented();
  j["manifold"] = t.manifold();
  j["input_vertices"] = r.clean.input_vertices;
  j["input_faces"] = r.clean.input_faces;
  j["polygons_triangulated"] = r.polygons_triangulated;
  j["unreferenced_vertices_removed"] = r.clean.unreferenced_vertices_removed;
  j["vertices_welded"] = r.clean.vertices_welded;
  j["degenerate_faces_removed"] = r.clean.degenerate_faces_removed;
  j["vertices_split"] = r.vertices_split;
  j["holes_closed"] = r.holes_closed;
  j["faces_added"] = r.faces_added;
  j["input_boundary_loop_lengths"] = r.input_boundary_loop_lengths;
  j["flipped"] = r.flipped;
  // A volume is only defined for a closed surface.
  // Pairs of faces that cross each other (not counting neighbours meeting along a shared corner
  // or edge): the technique needs an embedded surface.
  // Counted up to kReportedSelfIntersections (self_intersections_capped: there may be more).
  const std::size_t pairs = count_self_intersections(lm.mesh.positions.data(), lm.mesh.vertex_count(),
                                                     lm.mesh.triangles.data(), lm.mesh.face_count(),
                                                     kReportedSelfIntersections);
  j["self_intersections"] = pairs;
  j["self_intersections_capped"] = pairs == kReportedSelfIntersections;
  j["volume"] = t.closed() ? nlohmann::ordered_json(r.volume) : nlohmann::ordered_json(nullptr);
  j["area"] = r.area;
  j["bbox"] = {{"min", r.bbox.min}, {"max", r.bbox.max}, {"diagonal", r.bbox.diagonal()}};
  j["has_colors"] = lm.mesh.has_colors();
  j["has_texcoords"] = lm.mesh.has_texcoords();
  j["texture"] = lm.mesh.texture.width > 0 ? "embedded" : lm.mesh.texture_path;
  j["time_s"] = r.time_s;
  j["peak_rss_mb"] = peak_rss_mb();

  if (a.flag("--json")) {
    print_json(j);
    return 0;
  }
  std::printf("%s\n", r.source.c_str());
  std::printf("  vertices %zu, faces %zu, edges %zu\n", t.vertices, t.faces, t.edges);
  std::printf("  closed %s, oriented %s, manifold %s, components %zu, genus %lld\n",
              t.closed() ? "yes" : "no", t.oriented() ? "yes" : "no", t.manifold() ? "yes" : "no",
              t.components, t.genus);
  if (!t.closed()) std::printf("  %s\n", describe_boundary_loops(t.boundary_loop_lengths()).c_str());
  if (t.closed()) std::printf("  volume %.9g%s\n", r.volume, r.flipped ? " (after flipping the inside-out mesh)" : "");
  std::printf("  self-intersecting face pairs %zu%s\n", pairs,
              pairs == kReportedSelfIntersections ? " or more (counting stops there)" : "");
  std::printf("  area %.9g\n", r.area);
  std::printf("  bbox [%.6g %.6g %.6g] .. [%.6g %.6g %.6g], diagonal %.6g\n", r.bbox.min[0], r.bbox.min[1],
              r.bbox.min[2], r.bbox.max[0], r.bbox.max[1], r.bbox.max[2], r.bbox.diagonal());
  std::printf("  cleaning: %zu unreferenced vertices dropped, %zu vertices welded, %zu zero-area faces removed,"
              " %zu polygons triangulated\n",
              r.clean.unreferenced_vertices_removed, r.clean.vertices_welded, r.clean.degenerate_faces_removed,
              r.polygons_triangulated);
  if (r.holes_closed) std::printf("  closed %zu holes with %zu faces\n", r.holes_closed, r.faces_added);
  std::printf("  read and checked in %.3f s\n", r.time_s);
  return 0;
}

}  // namespace silclip
