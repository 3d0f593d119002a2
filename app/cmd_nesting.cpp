// silclip nesting: the nesting inspector on the command line — where a hull made anywhere
// leaves the original, by how much, where it is tight and where loose (hull/nesting_inspection).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "core/input_error.h"
#include "hull/nesting_inspection.h"
#include "json_output.h"
#include "mesh/load_mesh.h"
#include "mesh/write_mesh.h"

namespace silclip {

const char* const kNestingHelp =
    "usage: silclip nesting ORIGINAL [--outer HULL] [--inner HULL] [--close-holes]\n"
    "                       [--split-vertices] [-o OUT.ply] [--mark hull|original] [--json]\n"
    "\n"
    "Inspects hulls made anywhere (this tool, another simplifier, a cage tool, a hand edit)\n"
    "against ORIGINAL: an outer hull must enclose it, an inner hull must be enclosed by it. For\n"
    "each hull: the independent nesting check's verdict (exact winding numbers and edge\n"
    "crossings, as silclip hull --verify), the original's vertices on the wrong side (strictly\n"
    "outside the outer hull, strictly inside the inner one), the edges crossing, the violation\n"
    "regions (the original's faces on the wrong side, connected through shared edges; largest\n"
    "excursion first, each with its faces, area, largest distance from the hull absolute and as a\n"
    "fraction of the original's bounding-box diagonal, and the point where it is reached), the\n"
    "hull's self-intersecting face pairs, how loose it is (the largest and the area-weighted\n"
    "mean distance from the hull's surface to the original's, sampled), the volume ratio and\n"
    "the time of each step.\n"
    "\n"
    "  --outer HULL        an outer hull to inspect (a closed mesh file)\n"
    "  --inner HULL        an inner hull to inspect; at least one of the two is needed\n"
    "  --close-holes       close ORIGINAL's boundary loops first (hulls must be closed as\n"
    "                      given; inside-out, open or non-manifold hulls are refused)\n"
    "  --split-vertices    give each fan at a non-manifold vertex of ORIGINAL its own vertex\n"
    "  -o OUT.ply          binary PLY with per-vertex colours: the distance map from tight\n"
    "                      (blue) to loose (yellow), its scale in the file's comment and on\n"
    "                      stdout, and the wrong side in red. With both --outer and --inner,\n"
    "                      the outer hull's inspection is written (and said)\n"
    "  --mark hull         the hull coloured by its distance to the original; red: its\n"
    "                      vertices on the wrong side of the original (default)\n"
    "  --mark original     the original coloured by its distance to the hull; red: its\n"
    "                      vertices on the wrong side of the hull\n"
    "  --json              print one JSON object: original, outer, inner (each: nested,\n"
    "                      message, vertices_wrong_side, hull_vertices_wrong_side,\n"
    "                      edges_crossing, regions, region_count, self_intersections, max_gap,\n"
    "                      mean_gap, max_excursion, volume_ratio, time_s, steps), output, time_s\n"
    "\n"
    "Exit status: 0 when every hull given is nested, 1 when one is not, 2 on bad usage or input\n"
    "(one line naming the file). A hull that does not overlap ORIGINAL is not nested, not an\n"
    "error.\n";

namespace {

using Clock = std::chrono::steady_clock;

// A hull as given: closed, manifold, oriented, outward. Unlike ORIGINAL nothing is repaired:
// the inspection is of the file as it is.
LoadedMesh load_hull(const std::string& path, const char* option) {
  LoadOptions lo;
  lo.require_closed = false;
  LoadedMesh lm;
  try {
    lm = load_mesh(path, lo);
  } catch (const InputError& e) {
    // The loader's remedy for a non-manifold vertex is an option of ORIGINAL's, not of a hull's.
    std::string what = e.what();
    const std::string remedy = "; pass --split-vertices to give each fan its own vertex";
    const std::size_t at = what.find(remedy);
    if (at == std::string::npos) throw;
    throw InputError(what.substr(0, at) + "; a hull must be manifold (--split-vertices applies to ORIGINAL only)");
  }
  if (!lm.report.topology.closed())
    throw InputError(path + ": open hull (" + option + "): " +
                     describe_boundary_loops(lm.report.topology.boundary_loop_lengths()) +
                     "; a hull must be closed (--close-holes applies to ORIGINAL only)");
  if (lm.report.flipped)
    throw InputError(path + ": the hull (" + option +
                     ") is inside out (negative volume: its faces wind clockwise seen from outside); reverse its faces");
  for (const auto& n : lm.report.notices) defer_notice(path + ": " + n);
  return lm;
}

nlohmann::ordered_json xyz(const double p[3]) { return nlohmann::ordered_json::array({p[0], p[1], p[2]}); }

constexpr std::size_t kRegionsListed = 1000;  // in the JSON; region_count has them all

nlohmann::ordered_json inspection_json(const std::string& path, const RawMesh& hull, const NestingInspection& n) {
  nlohmann::ordered_json j;
  j["model"] = path;
  j["faces"] = hull.face_count();
  j["vertices"] = hull.vertex_count();
  j["nested"] = n.nested();
  j["message"] = n.report.message();
  j["vertices_wrong_side"] = n.vertices_wrong_side;
  j["hull_vertices_wrong_side"] = n.hull_vertices_wrong_side;
  j["edges_crossing"] = n.edges_crossing;
  j["region_count"] = n.regions.size();
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < n.regions.size() && i < kRegionsListed; ++i) {
    const ViolationRegion& g = n.regions[i];
    regions.push_back({{"faces", g.faces.size()},
                       {"area", g.area},
                       {"max_excursion", g.max_excursion},
                       {"max_excursion_rel", g.max_excursion_rel},
                       {"point", xyz(g.point)}});
  }
  j["regions"] = regions;
  j["max_excursion"] = n.max_excursion;
  j["max_excursion_rel"] = n.max_excursion_rel;
  j["self_intersections"] = n.self_intersections;
  j["self_intersections_capped"] = n.self_intersections_capped;
  j["max_gap"] = n.max_gap;
  j["max_gap_rel"] = n.max_gap_rel;
  j["max_gap_point"] = xyz(n.max_gap_point);
  j["mean_gap"] = n.mean_gap;
  j["mean_gap_rel"] = n.mean_gap_rel;
  j["volume"] = n.hull_volume;
  j["volume_ratio"] = n.volume_ratio;
  const NestingReport& r = n.report;
  j["check"] = {{"points_tested", r.points_tested},
                {"points_outside", r.points_outside},
                {"points_on_surface", r.points_on_surface},
                {"edges_tested", r.edges_tested},
                {"edges_crossing", r.edges_crossing},
                {"outer_edges_tested", r.outer_edges_tested},
                {"outer_edges_crossing", r.outer_edges_crossing},
                {"unresolved", r.unresolved}};
  j["time_s"] = n.time_s;
  j["steps"] = {{"check_s", n.steps.check_s},
                {"sides_s", n.steps.sides_s},
                {"regions_s", n.steps.regions_s},
                {"distances_s", n.steps.distances_s},
                {"self_intersections_s", n.steps.self_intersections_s}};
  return j;
}

void print_inspection(const char* which, const std::string& path, const RawMesh& hull, const NestingInspection& n) {
  std::printf("%s hull %s (%zu faces): %s\n", which, path.c_str(), hull.face_count(),
              n.nested() ? "nested" : "NOT NESTED");
  // The check's message speaks of its own outer and inner meshes.
  std::printf("  check (%s): %s\n",
              n.side == HullSide::kOuter ? "outer = the hull, inner = the original" : "outer = the original, inner = the hull",
              n.report.message().c_str());
  std::printf("  wrong side: %zu of the original's vertices, %zu of the hull's; %zu edges crossing\n",
              n.vertices_wrong_side, n.hull_vertices_wrong_side, n.edges_crossing);
  std::printf("  violation regions: %zu", n.regions.size());
  if (!n.regions.empty())
    std::printf(" (max excursion %.6g = %.3g of the diagonal)", n.max_excursion, n.max_excursion_rel);
  std::printf("\n");
  for (std::size_t i = 0; i < n.regions.size() && i < 5; ++i) {
    const ViolationRegion& g = n.regions[i];
    std::printf("    %zu: %zu faces, area %.6g, excursion %.6g (%.3g) at %.9g,%.9g,%.9g\n", i + 1, g.faces.size(),
                g.area, g.max_excursion, g.max_excursion_rel, g.point[0], g.point[1], g.point[2]);
  }
  if (n.regions.size() > 5) std::printf("    ... %zu more\n", n.regions.size() - 5);
  std::printf("  self-intersecting face pairs: %zu%s\n", n.self_intersections,
              n.self_intersections_capped ? " (search capped)" : "");
  std::printf("  gap to the original: max %.6g (%.3g of the diagonal), mean %.6g (%.3g)\n", n.max_gap, n.max_gap_rel,
              n.mean_gap, n.mean_gap_rel);
  std::printf("  volume ratio (hull / original): %.6f\n", n.volume_ratio);
  std::printf("  time: %.3f s (check %.3f, sides %.3f, regions %.3f, distances %.3f, self-intersections %.3f)\n",
              n.time_s, n.steps.check_s, n.steps.sides_s, n.steps.regions_s, n.steps.distances_s,
              n.steps.self_intersections_s);
}

// Tight (blue) → loose (yellow) through cyan and green; red is kept for the wrong side.
void ramp(double t, float rgb[3]) {
  static const float stops[4][3] = {{0.10f, 0.20f, 0.90f}, {0.10f, 0.80f, 0.90f}, {0.20f, 0.80f, 0.20f},
                                    {0.95f, 0.90f, 0.20f}};
  t = std::clamp(t, 0.0, 1.0) * 3;
  const int k = std::min(2, static_cast<int>(t));
  const float u = static_cast<float>(t - k);
  for (int c = 0; c < 3; ++c) rgb[c] = stops[k][c] + u * (stops[k + 1][c] - stops[k][c]);
}

}  // namespace

int cmd_nesting(const Args& argv) {
  const Clock::time_point t0 = Clock::now();
  const CliArgs a = parse_model_args("nesting", argv,
                                     {{"--outer", true}, {"--inner", true}, {"--close-holes", false},
                                      {"--split-vertices", false}, {"--output", true}, {"--mark", true},
                                      {"--json", false}},
                                     "ORIGINAL");
  if (!a.has("--outer") && !a.has("--inner"))
    throw InputError("nesting needs --outer HULL or --inner HULL (or both); see silclip nesting --help");
  const std::string mark = a.value("--mark", "hull");
  if (mark != "hull" && mark != "original")
    throw InputError("--mark '" + mark + "': use hull or original");
  if (a.has("--mark") && !a.has("--output")) throw InputError("--mark needs -o OUT.ply");
  const std::string out =
      a.has("--output") ? output_file_option(a, "--output", {".ply"}, "nesting writes .ply (binary, with vertex colours)")
                        : std::string();

  const LoadedMesh original = load_closed_model(a);
  struct Hull {
    const char* which;
    std::string path;
    LoadedMesh mesh;
    NestingInspection inspection;
  };
  std::vector<Hull> hulls;
  for (const char* which : {"outer", "inner"}) {
    const std::string option = std::string("--") + which;
    if (!a.has(option)) continue;
    Hull h{which, a.value(option), load_hull(a.value(option), option.c_str()), {}};
    if (h.mesh.mesh.face_count() > 10 * original.mesh.face_count())
      defer_notice("note: " + h.path + " has " + std::to_string(h.mesh.mesh.face_count()) +
                   " faces, more than 10 times the original's " + std::to_string(original.mesh.face_count()) +
                   ": inspected all the same");
    hulls.push_back(std::move(h));
  }
  for (Hull& h : hulls)
    h.inspection = inspect_nesting(original.mesh, h.mesh.mesh,
                                   std::string(h.which) == "outer" ? HullSide::kOuter : HullSide::kInner);

  nlohmann::ordered_json j;
  const RawMesh& om = original.mesh;
  j["original"] = {{"model", original.report.source},
                   {"faces", om.face_count()},
                   {"vertices", om.vertex_count()},
                   {"diagonal", original.report.bbox.diagonal()},
                   {"volume", original.report.volume}};
  for (const Hull& h : hulls) j[h.which] = inspection_json(h.path, h.mesh.mesh, h.inspection);

  std::string written;
  if (!out.empty()) {
    const Hull& h = hulls.front();  // the outer one when both are given
    const NestingInspection& n = h.inspection;
    const bool on_hull = mark == "hull";
    RawMesh m = on_hull ? h.mesh.mesh : om;
    m.corner_texcoords.clear();
    m.corner_normals.clear();
    const std::vector<double>& d = on_hull ? n.hull_vertex_distance : n.original_vertex_distance;
    const std::vector<std::uint8_t>& wrong = on_hull ? n.hull_wrong_side : n.original_wrong_side;
    double scale = 0;
    for (std::size_t v = 0; v < d.size(); ++v)
      if (!wrong[v]) scale = std::max(scale, d[v]);
    m.colors.assign(4 * m.vertex_count(), 1.0f);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      float* c = &m.colors[4 * v];
      if (wrong[v]) {
        c[0] = 1.0f, c[1] = 0.0f, c[2] = 0.0f;
      } else {
        ramp(scale > 0 ? d[v] / scale : 0.0, c);
      }
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "silclip nesting: the %s%s coloured by its distance to the %s: blue 0 (tight) .. cyan, green .. "
                  "yellow %.9g (loose) = %.4g of the original's diagonal; red: on the wrong side",
                  on_hull ? h.which : "original", on_hull ? " hull" : "", on_hull ? "original" : (std::string(h.which) + " hull").c_str(),
                  scale, n.diagonal > 0 ? scale / n.diagonal : 0.0);
    write_ply(out, m, {line});
    written = line;
    j["output"] = {{"path", out},
                   {"mark", mark},
                   {"hull", h.which},
                   {"scale", scale},
                   {"scale_rel", n.diagonal > 0 ? scale / n.diagonal : 0.0}};
  }
  const double total = std::chrono::duration<double>(Clock::now() - t0).count();
  j["time_s"] = total;
  bool all_nested = true;
  for (const Hull& h : hulls) all_nested = all_nested && h.inspection.nested();
  if (a.flag("--json")) {
    print_json(j);
  } else {
    std::printf("original %s: %zu faces, %zu vertices, bounding-box diagonal %.6g\n", original.report.source.c_str(),
                om.face_count(), om.vertex_count(), original.report.bbox.diagonal());
    for (const Hull& h : hulls) print_inspection(h.which, h.path, h.mesh.mesh, h.inspection);
    if (!out.empty()) std::printf("wrote %s: %s\n", out.c_str(), written.c_str() + std::string("silclip nesting: ").size());
    std::printf("total %.3f s\n", total);
  }
  return all_nested ? 0 : 1;
}

}  // namespace silclip
